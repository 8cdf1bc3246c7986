"""Where the installed libancf.so is (written by the installation).

This source-tree copy knows no path: ``cmake --install`` (option
ANCF_PYTHON) and ``pip install`` with ANCF_LIBRARY set replace it with one
naming the library they installed against, so an installed package finds
its library without any environment variable.
"""
LIBRARY = None
