"""Baseline controllers evaluated with the same command and metrics as the learned policy.

``RandomPolicy``: uniform actions in [-1, 1]. ``APFPolicy``: an artificial potential field
controller that reads only the state vector (what the sonar and the navigation system report).
"""

from etsac.baselines.apf import APFGains, APFPolicy
from etsac.baselines.random import RandomPolicy

__all__ = ["APFGains", "APFPolicy", "RandomPolicy"]
