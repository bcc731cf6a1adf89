"""etsac: event-triggered soft actor-critic for AUV collision avoidance (2D and 3D)."""

__version__ = "0.1.0"


def load_policy(run_dir_or_checkpoint, device="cpu", which: str = "latest"):
    """The deterministic policy of a run directory (its latest.pt, the final policy, unless
    ``which="best"``) or checkpoint; see ``etsac.policy.load_policy``.

    Defined here so that ``import etsac`` stays light: torch and the learner load on first call.
    """
    from etsac.policy import load_policy as _load_policy

    return _load_policy(run_dir_or_checkpoint, device=device, which=which)


def export_onnx(run_dir_or_checkpoint, path, which: str = "latest"):
    """Write the deterministic actor as an ONNX file; see ``etsac.policy.export_onnx``.

    Needs ``pip install 'etsac[onnx]'``. Defined here so that ``import etsac`` stays light.
    """
    from etsac.policy import export_onnx as _export_onnx

    return _export_onnx(run_dir_or_checkpoint, path, which=which)


__all__ = ["__version__", "export_onnx", "load_policy"]
