"""companion.service"""
