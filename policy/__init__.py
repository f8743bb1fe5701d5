"""Driving policies: the privileged expert (``policy.expert``) and learned agents.

This package import stays free of torch: learned policies import it in their own
modules, the expert needs numpy only.
"""
