# pushr_bridge + pushr_fake_car on data/scenarios/ex1.yaml (two cars, two blocks) without hardware.
# The k-th car drives the scenario's k-th robot. See hw_bridge/README.md for every key.
cars:
  - name: car1
  - name: car2
rate: 50                     # Hz: one MPC step per car per period
frame_id: map
safety:
  pose_timeout: 0.2          # s: an older pose zeros every car and holds the schedule
  max_speed: 0.5             # m/s
  max_steering: 0.38         # rad: needs servo_min 0.0 / servo_max 1.0 on the car
  wait_for_start: true       # rostopic pub -1 /pushr/start std_msgs/Empty
mpc:                         # one weight set for every car (data/config/mpc.yaml has every key)
  cross_track_weight: 200
  timing_weight: 20
  collision_weight: 15
fake_car:
  pose_rate: 20              # Hz, as mushr_sim's racecar_state
  command_timeout: 0.2       # s, the mux's
