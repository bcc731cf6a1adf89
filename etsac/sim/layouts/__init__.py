"""Where episodes happen: explicit layouts, their batched tensors (scenes), random layouts, prefetched next episodes and
the shipped layout suites."""
