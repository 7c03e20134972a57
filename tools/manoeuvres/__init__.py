"""Standard manoeuvres with public pass/fail numbers, behind `ecas manoeuvre fmvss126 | iso3888-2`
(cli.py): the FMVSS 126 sine with dwell (sine_with_dwell.py), the ISO 3888-2 double lane change's
course, line and speed profile (iso3888_course.py), its closed-loop run and test series
(iso3888_run.py).
"""
