"""Training METDrive and its baselines on recorded expert episodes.

- :mod:`.train`: :func:`~.train.train` and :func:`~.train.train_folder`;
- :mod:`.recipe`: :class:`~.recipe.TrainRecipe`, every choice that decides the weights, and their defaults;
- :mod:`.data`: the sample-dict contract, :class:`~.data.TrainingData`, the episode-wise split;
- :mod:`.spec`: :class:`~.spec.InputSpec`, how inputs were built (read back by the learned agent);
- :mod:`.report`: the CSV log and the loss-curve plot.

Import from the submodules: this package file stays empty so that the agent, which reads
:mod:`.spec`, does not load the training stack.
"""
