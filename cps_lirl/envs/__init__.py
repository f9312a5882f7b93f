"""Environments: assembly, traffic (libsumo), evgrid (Gymnasium, and a per-charger PettingZoo view in
``evgrid_pz``). One contract for all (see DESIGN.md)."""
