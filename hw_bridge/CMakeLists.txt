# The ROS 1 bridge comes with its own issue; see README.md in this folder.
