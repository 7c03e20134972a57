"""SUMO co-simulation boundary: the only package in ECAS that imports libsumo.

`SumoWorld` owns one libsumo simulation (libsumo allows one per process). It inserts the ego
(SUMO does not drive it: the plant does, and `push_ego` moves it every step so SUMO's traffic
reacts to it), inserts scenario obstacles, converts SUMO vehicles to `Obstacle` records, reads the
network's lanes and connections for the ego's road model (bridge/road/: `SumoWorld.ego_road`) and the
signals and right of way ahead of the ego.

  boundary.py   libsumo's exceptions -> EcasError; SUMO's angle <-> ECAS's heading
  options.py    SUMO's options, the XML pre-validation of its input files, the argument checks
  world.py      SumoWorld: start / attach / close, stepping, collisions, arrivals and teleports
  network.py    SumoNetwork: typed, cached lane records (LaneInfo, Link) and the lane-level queries
  vehicles.py   Fleet: egos and obstacles inserted or taken over, push_ego, obstacles read back

Conventions and error handling at this boundary: see boundary.py.
"""

from .boundary import psi_from_sumo_angle, sumo_angle_from_psi
from .network import LaneInfo, Link, SumoNetwork
from .options import read_sumocfg
from .vehicles import EgoTakeover, SumoVehicleState
from .world import SumoWorld

__all__ = [
    "EgoTakeover",
    "LaneInfo",
    "Link",
    "SumoNetwork",
    "SumoVehicleState",
    "SumoWorld",
    "psi_from_sumo_angle",
    "read_sumocfg",
    "sumo_angle_from_psi",
]
