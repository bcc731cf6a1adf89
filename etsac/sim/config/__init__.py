"""The scenario configuration, the named scenarios and the memory layout of batched tensors."""
