"""The ego's road model on a SUMO network: the lane-level route along SUMO's connections, its
reference geometry with lane changes, the drivable corridor per station, and the stop lines of
signals and right of way. libsumo-free: the network facts come from bridge.sumo."""
