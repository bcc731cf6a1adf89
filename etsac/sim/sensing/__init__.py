"""What the vehicle senses: geometry, the imperfect sonar and navigation, the state vector (Eq. (24)) and its names."""
