 {normal: [mean, sigma]}, drawn once per  wrist_3
gripper: