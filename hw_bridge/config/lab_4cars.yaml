# Four real MuSHR cars under motion capture (a template: put your cars' names in the scenario's robot order).
# Each car runs its own MuSHR stack (teleop.launch: vesc, mux, joystick); OptiTrack publishes /carNN/car_pose
# with the rigid body's origin calibrated to the rear axle (or give rear_axle_offset). See hw_bridge/README.md.
cars:
  - name: car30
  - name: car31
  - name: car32
  - name: car33
rate: 50
frame_id: map
topics:
  estop: /pushr/estop        # std_msgs/Bool: true stops every car at once
  start: /pushr/start        # std_msgs/Empty: starts (or resumes after an e-stop)
  status: /pushr/bridge_status
safety:
  pose_timeout: 0.2
  pose_age_from: stamp       # 'arrival' if the capture PC's clock is not synchronised (chrony) with this one
  max_speed: 0.5
  max_steering: 0.38
  wait_for_start: true
  start_position_tolerance: 0.3
  start_yaw_tolerance: 0.5
  time_slack: 30
  final_zero_duration: 0.5
mpc:
  cross_track_weight: 200
  timing_weight: 20
  collision_weight: 15
planning_time_limit: 30
