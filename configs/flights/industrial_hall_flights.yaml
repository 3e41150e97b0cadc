# The industrial_hall global-planning study (the paper's real-world experiment, in simulation):
# one mapping flight at 1.5 m that flies start -> goal of pair A, then start -> goal of pair B,
# like the paper's two MAV flights fused into one map. Pair A spans 18.1 m (the paper's LiDAR path
# is 18.1-19.4 m), pair B 26.4 m (paper: 29.1-30.7 m). Every leg keeps >= 0.7 m from the columns
# (checked with: augplan_world_plan --layout industrial_hall --height 1.5 --band 1.2 --waypoints ...).
# The pairs themselves: configs/missions/hall_pair_{A,B}.yaml.
vars:
  hall_flight:
    - [0.6, 1.9, 1.5]     # lead-in: the forward camera sees pair A's start before passing it
    - [2.0, 2.0, 1.5]     # A start
    - [10.0, 2.5, 1.5]
    - [13.0, 8.0, 1.5]
    - [16.0, 13.5, 1.5]   # A goal
    - [11.0, 10.0, 1.5]
    - [3.0, 9.0, 1.5]     # B start
    - [9.0, 13.5, 1.5]
    - [13.0, 16.5, 1.5]
    - [21.0, 17.5, 1.5]
    - [28.0, 17.5, 1.5]   # B goal
