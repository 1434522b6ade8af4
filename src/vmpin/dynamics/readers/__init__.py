"""Readers of hydrodynamic parameters: one file per format, found by ``registry.py``.

``read(option, path, fmt, model)`` is what ``vmpin.load(..., hydrodynamics=...)`` calls.
Plugin formats: ``uuv_simulator.py`` (with ``uuv_shapes.py``), ``gz_sim.py``; model-file
formats: ``urdf_gazebo.py``; a Python dict: ``python_dict.py``; link masses as Gazebo lumps them:
``lumped_masses.py``; XML number parsing shared by
the plugin readers: ``xml_values.py``. A new format is one new file declaring
``PLUGIN_FORMAT`` or ``MODEL_FILE_FORMAT`` (see ``registry.py``).
"""

from .registry import read

__all__ = ["read"]
