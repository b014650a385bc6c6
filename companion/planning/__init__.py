"""companion.planning: the receding-horizon DDP landing planner (issue 5).

- :mod:`.problem`: the landing problem (dynamics, named cost terms, named penalties);
- :mod:`.ddp`: the DDP driver and the numpy reference pass;
- :mod:`.casadi_ddp`: the generated pass (compiled C, or CasADi's virtual machine);
- :mod:`.receding`: the receding-horizon planner the supervisor drives;
- :mod:`.transcription`: an independent IPOPT solve of the same problem (checks);
- :mod:`.point_mass`, :mod:`.figures`, :mod:`.bench`: closed loop, figure, benchmark.

See docs/planner.md.
"""
