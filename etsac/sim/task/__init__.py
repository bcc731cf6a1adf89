"""The task: obstacle motion, the terminal rules (A) and the reward (Eq. (32))."""
