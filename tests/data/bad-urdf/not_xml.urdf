This is a robot, honestly: joint1 revolute about z, 0.1 m up.
