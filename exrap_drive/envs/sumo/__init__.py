"""The SUMO delivery world: network folders, skills on libsumo, the delivery task."""
