# The simulator loop (the vehicle, its sensors and the world have their own files).

# How often the evaluator's truth is computed: the body's clearance to the nearest obstacle
# (contacts) and the distance from the drone's centre to it (d_min). Hz, [10, 1000].
contact_check_rate_hz: 200
# Obstacles farther than this from the drone are not searched for; such distances read as
# infinite. m, [0.5, 50].
obstacle_search_radius_m: 5.0
# End the flight at the first contact (true), or count contacts and fly on (false).
stop_on_collision: false
