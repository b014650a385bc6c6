"""companion.planning"""
