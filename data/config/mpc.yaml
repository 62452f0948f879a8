# TrackingMPC parameters (ompl_pushr/control/MPCParameters.h): the paper's values (PuSHR, Sec. IV-D/F, V)
# and the original code's where the paper is silent (docs/original-pushr.md §5). Every key is
# optional; this file spells out the defaults. Load with ompl_pushr::loadMPCParameters().
# The car (wheelbase, footprints) and the contact (whose stable-pushing limit caps the push steering)
# are not MPC parameters: they come from the scenario's physics (ompl_pushr/state_spaces/PushingPhysics.h).

speed: 0.4                   # m/s, v: the speed of every moving rollout (and of the plans)

# Control library: K sequences (the stop included) of N steps of dt, dispersion-selected from the
# mother set of steering_blocks constant-steering blocks over steering_levels values.
rollout_count: 30            # K
horizon_steps: 12            # N
step_duration: 0.125         # s, dt (N dt v = 0.6 m)
steering_levels: 9           # odd, so that straight is a level
steering_blocks: 3
free_steering_limit: 0.38    # rad, the original MPC's range: authority beyond the plans' 0.314
push_steering_limit: 0.38    # rad: the servo's range; never above the physics' stable-pushing limit (0.17 by default)

# Reference
look_ahead_distance: 0.6     # m, d_thr
push_steering_lead: 0.15     # m before the plan's push where the push-limited steering takes over
progress_window: 1.0         # m of plan searched for the next progress point
sample_spacing: 0.02         # m between the samples the plan is resampled into
cross_track_model: path      # path | reference_line (the original's line through the reference point)

# Cost a_cte J_cte + a_time J_time + a_col J_col (eq. 1-3)
cross_track_weight: 200      # a_cte
timing_weight: 20            # a_time
collision_weight: 15         # a_col
collision_scale: 0.5         # m: 2 - d / scale per other robot and step ...
collision_cutoff: 0.75       # m: ... while d <= cutoff
timing_offset: 0.0           # s behind schedule to aim for (the original's timing term amounts to 1.5)

# Termination and gears
goal_tolerance: 0.02         # m: finished this close to the final pose (or past it)
gear_switch_tolerance: 0.05  # m: the gear changes this close to a cusp (or past it)
blocked_cusp_tolerance: 0.15 # m: ... or this close when no moving rollout is feasible

# Feasibility: rollouts whose (planning or carrying) footprint leaves the arena are never chosen
avoid_obstacles: true        # static obstacles make rollouts infeasible too
obstacle_clearance: 0.01     # m the body (and a pushed block) keeps from walls and obstacles

# Inter-robot avoidance beside collision_weight (all off for the GP baseline)
yield_to_others: true        # moving rollouts whose car body soon meets another car's are infeasible
yield_clearance: 0.02        # m between two car bodies below which a rollout yields
yield_steps: 4               # rollout steps the yield looks at (0.5 s)
hold_schedule_for_laggards: true  # the shared plan clock waits while a robot is far behind
schedule_hold_lag: 0.5       # s behind schedule that holds the shared clock
schedule_hold_rate: 0.25      # plan s per s while held (never 0)
