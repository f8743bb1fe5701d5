"""Training of the learned policies: losses, MGN, the trainer, checkpoints, CLI.

Import the submodules (``policy.train.trainer``, ``policy.train.checkpoint`` ...);
this package itself imports nothing so ``policy train --help`` needs no torch.
"""
