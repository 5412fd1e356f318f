"""ROS adapters: the only part of cae_explore that imports rospy or message classes."""
