"""The command line: help lists the commands; the README's test command is what CI runs."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_help_lists_the_commands() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "companion", "--help"], capture_output=True, text=True, check=True
    ).stdout
    for cmd in ["arm", "takeoff", "track", "land", "abort", "status", "simulate", "campaign",
                "sitl", "detect", "plot", "replay", "bench", "profile"]:
        assert re.search(rf"^\s+{cmd}\s", out, re.M), cmd


def test_ci_runs_the_readme_test_command_verbatim() -> None:
    readme = (ROOT / "README.md").read_text()
    block = readme.split("## Quick start", 1)[1].split("```sh", 1)[1].split("```", 1)[0]
    commands = [line for line in block.strip().splitlines() if line.strip()]
    assert len(commands) == 2, "the quick start is exactly two commands"
    assert "companion simulate" in commands[0]
    ci = (ROOT / ".ci" / "run").read_text()
    assert commands[1] in ci.splitlines()
