"""etsac's simulator seen through other libraries' interfaces (optional dependencies).

``gymnasium``: a Gymnasium ``VectorEnv`` / single ``Env`` adapter and a Stable-Baselines3 ``VecEnv``
(``pip install -e ".[gym]"``, ``".[bench]"`` for SB3).
"""
