# a comment

  ,