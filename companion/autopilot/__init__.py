"""companion.autopilot"""
