"""The benchmark's frozen test splits, one YAML file per family and tier (``<family>-<tier>.yaml``,
format: ``etsac.sim.layouts.layout`` with its optional fields), made by
``python -m etsac.sim.layouts.make_splits`` (``etsac.sim.layouts.families.splits``)."""
