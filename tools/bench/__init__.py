"""`ecas bench planner | run | can`: timing benchmarks (cli.py). planner.py replays a recorded closed
loop through the nominal MPC on each solver, against the cvxpy formulation of the same QP
(cvxpy_baseline.py); run.py times the default SUMO scenario; can.py the CAN layer per 10 ms cycle;
samples.py turns timing samples into statistics; report.py formats the planner and run results.
"""
