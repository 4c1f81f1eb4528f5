"""Experiments of symbol perception (thesis 7.7) on the dataset and the simulator.

- `samples`: training and failure samples, read from the dataset or rendered and cached;
- `dataset_run`: training on the dataset's training samples, evaluation on its failures;
- `figures`: figure 7.4 (c) and the confusion matrices of an evaluation;
- `benchmark`: ms per frame and exact match, pre-filtered against plain region growing.

The perception itself (the PCL core, the templates, the node) is `rs_symbol_grounding`,
which knows nothing of the dataset; docs/perception.md describes both.
"""
