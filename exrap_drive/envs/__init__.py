"""Environments: the protocol, the household adapter, the SUMO delivery world, gymnasium ids."""
