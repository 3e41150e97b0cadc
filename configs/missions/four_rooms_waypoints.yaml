# The online-planning study of the paper (Sec. Experiments, Simulation): 7 hand-picked waypoints in
# the four_rooms world at 1.2 m height, two in each of three rooms and one in the fourth; every
# ordered pair is a trial (7 * 6 = 42). Each keeps >= 0.9 m from furniture and walls (checked with
# augplan_world_plan --layout four_rooms --height 1.2 --band 1.6 --waypoints ...). Doorways are
# 1.0 m wide, so a 0.3 m collision radius leaves 0.2 m on each side.
vars:
  four_rooms_waypoints:
    - [-3.0, -1.2, 1.2]   # 0 room A (dining), by the shelf
    - [-3.0, 1.5, 1.2]    # 1 room C (bedroom), west
    - [-1.2, 1.0, 1.2]    # 2 room C, near the centre
    - [3.0, 3.2, 1.2]     # 3 room D (storage), north-east
    - [1.2, 1.2, 1.2]     # 4 room D, near the centre
    - [3.3, -1.8, 1.2]    # 5 room B (office), east
    - [1.5, -1.2, 1.2]    # 6 room B, near the centre
