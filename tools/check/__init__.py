"""`ecas check --out DIR`: the hardening campaign, counted, in DIR/reliability.md.

Every case injects a fault (or a bad input, or a standard manoeuvre), counts what it injected and
what the system detected, and says whether the case holds. Exit code 0 only when every case holds,
1 otherwise (the report says which and why), 2 for bad arguments.

  bad_input      each malformed scenario / network / route file / sweep / option / CAN log gives exit
                 code 2 and one `error:` line naming the file (and the key) as given, no traceback (with
                 the paths as given and in the other form); the plugin API's misuses a ConfigError
  solver.*       forced infeasibility (every lane blocked closer than the braking distance),
                 OSQP max_iter = 1, a NaN in the state estimate, an exception inside the solver call:
                 finite commands within the actuator limits, each failure counted in summary.json,
                 the minimal-risk manoeuvre (MRM) after K consecutive failures (bridge/failures.py)
  sumo.*         the lead vanishes (removed / teleported by SUMO) mid-manoeuvre, a vehicle appears
                 beside the ego, SUMO removes the ego, the simulation ends early: detected within
                 one step, handled, reported (summary world_events, end_reason)
  can.*          drop, corrupt, delay, repeat, reorder, masquerade (wrong data ID), silence
                 (controller stall), one at a time: the ECU's counter for it equals the injected
                 count, nothing that failed a check reaches the plant, the safe state within 3 cycles
  limits         the command path under 10^4 sequences of adversarial planner outputs from a seeded
                 generator (NaN, +-inf, huge, subnormal, zero, on and just beyond each limit)
  soak           dense looping traffic on long_loop (2 simulated minutes; --soak-minutes 30 for the
                 full length): no exception, no collision caused by the ego, RSS growth < 10 %
                 from 1/6 of the run (minute 5 of 30) to its end
  determinism.*  the same inputs give the same outputs: two processes (with seeded CAN faults), the
                 local pool against Dask (when `distributed` is installed)
  loss_of_control.*  torque vectoring off: an ice patch in a curve, a planner steering off the road, a
                 weaving planner: the minimal-risk manoeuvre with its cause, the event in summary.json,
                 a stop within 15 m of the road, the hazard lights on the bus
  robust.low_friction  the robust planner's pass at mu = 0.4 returns within the road
  collision_check.sumo_only  SUMO's per-lane collision that the footprint check does not see: said so
  interrupt.*    SIGINT / SIGTERM during a real-time `ecas run`: exit 130 / 143 with the summary
                 (end_reason interrupted), trace, plots and the closed CAN log
  sweep.*        SIGTERM / SIGKILL to a sweep's parent: no worker left 5 s later
  manoeuvre.*    FMVSS 126 sine with dwell with torque vectoring (must pass) and without (reported);
                 ISO 3888-2 double lane change at 80 km/h with torque vectoring (must pass: no cone
                 touched) and without (reported), each with its series 40..80 km/h

Each case runs in its own forked process (libsumo allows one simulation per process), two at a
time; DIR/cases/<case>/ holds its runs, DIR/check.json every result. The package: registry.py (the
campaign as data), one module per family of cases, child.py (the forked child), report.py, runner.py
(the command line).
"""

from .runner import main

__all__ = ["main"]
