"""Baseline controllers evaluated with the same command and metrics as the learned policy.

``RandomPolicy``: uniform actions in [-1, 1]. ``APFPolicy``: an artificial potential field
controller that reads only the state vector (what the sonar and the navigation system report).
``DWAPolicy`` (a dynamic window) and ``BugPolicy`` (Bug2) read the state and the sonar's beams;
``OraclePolicy`` plans on the true map, a reference rather than a competitor.
"""

from etsac.baselines.apf import APFGains, APFPolicy
from etsac.baselines.bug import BugGains, BugPolicy
from etsac.baselines.dwa import DWAGains, DWAPolicy
from etsac.baselines.oracle import OraclePolicy
from etsac.baselines.random import RandomPolicy

__all__ = ["APFGains", "APFPolicy", "BugGains", "BugPolicy", "DWAGains", "DWAPolicy", "OraclePolicy", "RandomPolicy"]
