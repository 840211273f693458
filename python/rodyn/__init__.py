"""rodyn: robot dynamics from Python (docs/python.md).

NumPy arrays in (any float64-convertible layout, converted once) and out. Quaternions are
[w, x, y, z] everywhere in rodyn; wxyz_from_xyzw / xyzw_from_wxyz convert explicitly.
Functions return fresh arrays; Data's fields (data.tau, data.M, ...) are read-only live views
whose base keeps the Data and its Model alive.
"""
from ._rodyn import *  # noqa: F401,F403
from ._rodyn import __doc__  # noqa: F401
