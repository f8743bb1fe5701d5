"""Build hook: ``mjtown-gymnasium.pth`` at the wheel root (regular, editable).

See ``mjtown_gym_autoload.py``; everything else is in pyproject.toml.
"""

import os
import shutil

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.command.editable_wheel import editable_wheel

PTH = "mjtown-gymnasium.pth"


class BuildPy(build_py):
    """``build_py`` that also copies the gymnasium auto-registration .pth."""

    def run(self):
        """See base class."""
        super().run()
        if not self.editable_mode:
            self.copy_file(PTH, os.path.join(self.build_lib, PTH))


class EditableWheel(editable_wheel):
    """``editable_wheel`` whose wheel root also holds the .pth."""

    def _install_namespaces(self, installation_dir, pth_prefix):
        super()._install_namespaces(installation_dir, pth_prefix)
        shutil.copy(PTH, os.path.join(installation_dir, PTH))


setup(cmdclass={"build_py": BuildPy, "editable_wheel": EditableWheel})
