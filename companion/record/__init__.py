"""companion.record"""
