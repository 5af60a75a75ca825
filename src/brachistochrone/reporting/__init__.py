"""The reporting layer: the one plotting style, the paper's figures drawn from stored tables,
the generated replication report, and the provenance record of a run."""
