"""Records the library's path in ancf/_config.py when ANCF_LIBRARY is set.

Everything else is in pyproject.toml; this file exists only for the
build_py step below, so that an installed package finds the libancf.so it
was installed against without any environment variable at run time.
"""
import os

from setuptools import setup
from setuptools.command.build_py import build_py


class build_py_with_library(build_py):
    def run(self):
        super().run()
        library = os.environ.get("ANCF_LIBRARY")
        if library:
            target = os.path.join(self.build_lib, "ancf", "_config.py")
            with open(target, "w") as f:
                f.write('"""Written by setup.py from ANCF_LIBRARY at '
                        'installation."""\nLIBRARY = %r\n'
                        % os.path.abspath(library))


setup(cmdclass={"build_py": build_py_with_library})
