<!-- PuSHR on MuSHR cars: pushr_bridge drives the cars of the configuration (any number of them) along the plan;
     with fake:=true, pushr_fake_car simulates those cars and the scenario's blocks behind the same topics.
     Run from the build tree (hw_bridge/README.md):
       ROS_PACKAGE_PATH=build/share roslaunch ompl_pushr_hw_bridge pushr.launch \
           config:=$PWD/hw_bridge/config/ex1_sim.yaml scenario:=$PWD/data/scenarios/ex1.yaml fake:=true
     then start with: rostopic pub -1 /pushr/start std_msgs/Empty -->
<launch>
  <arg name="config" doc="bridge configuration: cars, topics, rate, safety, the one MPC weight set"/>
  <arg name="scenario" doc="the scenario: arena, obstacles, blocks, physics"/>
  <arg name="plan" default="" doc="plan JSON (pushr plan -o); empty: plan from the cars' poses at the start"/>
  <arg name="fake" default="false" doc="simulate the cars and blocks (pushr_fake_car) instead of real cars"/>

  <node if="$(arg fake)" pkg="ompl_pushr_hw_bridge" type="pushr_fake_car" name="pushr_fake_car" output="screen"
        args="--config $(arg config) --scenario $(arg scenario)"/>

  <arg name="files" value="--config $(arg config) --scenario $(arg scenario)"/>
  <arg name="has_plan" value="$(eval plan != '')"/>
  <node if="$(arg has_plan)" pkg="ompl_pushr_hw_bridge" type="pushr_bridge" name="pushr_bridge" output="screen"
        required="true" args="$(arg files) --plan $(arg plan)"/>
  <node unless="$(arg has_plan)" pkg="ompl_pushr_hw_bridge" type="pushr_bridge" name="pushr_bridge"
        output="screen" required="true" args="$(arg files)"/>
</launch>
