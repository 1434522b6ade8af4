"""Everything that turns a model file (or a name) into the Pinocchio model of a :class:`~vmpin.models.robot.Robot`.

- ``sources.py``: where a model comes from (a file, a bundled model, an example-robot-data name);
- ``validate/``: input checks of the files before a parser sees them, and of the built model;
- ``loading.py``: :func:`vmpin.load`, one function per source format;
- ``rebuild.py``: a free-flyer root under a model, locked joints, renamed frames;
- ``composite.py``: composite joints (several joints in one body) split into simple ones;
- ``mimic.py``: mimic couplings, kept as the constraint ``q_mimic = k q + c`` (``M_red = G^T M G``);
- ``mounting.py``: :func:`vmpin.mount`, an arm put on a vehicle body.

The package's face stays empty: ``robot.py`` imports ``composite`` and ``mimic`` from here, and
``loading`` imports ``robot``, so nothing here imports ``loading`` at package import.
"""
