    mass: 0.3
  , yaw_deg: 180}0  # the UR base frame t to the table