"""Symbol perception (thesis chapter 7): surfaces and features from the PCL core
(`perception`), concept templates (`templates`), training, evaluation and `perceive`
(`pipeline`). docs/perception.md describes the layers and the public API."""
