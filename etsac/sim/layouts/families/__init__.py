"""The benchmark's layout families: seeded generators of hard layouts (cups, walls with gaps, forests,
convoys, ...) with named difficulty parameters and three tiers; docs/benchmark.md describes each.

``registry.FAMILIES`` maps a name to its ``Family``; ``draw.sample_family_scenes`` draws them for a
scenario whose ``layout.families`` is set (``task=bench``)."""
