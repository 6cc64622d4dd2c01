"""Plan execution on a simulated mobile manipulator (pybullet)."""
