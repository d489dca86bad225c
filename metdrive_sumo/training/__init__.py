"""Training METDrive and its baselines on recorded expert episodes.

- :mod:`.train`: :func:`~.train.train` and :class:`~.train.TrainSettings`;
- :mod:`.data`: the sample-dict contract, :class:`~.data.TrainingData`, the episode-wise split;
- :mod:`.spec`: :class:`~.spec.InputSpec`, how inputs were built (read back by the learned agent);
- :mod:`.report`: the CSV log and the loss-curve plot.

Import from the submodules: this package file stays empty so that the agent, which reads
:mod:`.spec`, does not load the training stack.
"""
