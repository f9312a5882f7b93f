"""Environments: assembly, traffic (libsumo), evgrid. One contract for all (see DESIGN.md)."""
