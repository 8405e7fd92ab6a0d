goal_x: 3
