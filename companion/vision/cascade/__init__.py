"""companion.vision.cascade"""
