"""Meshcat objects the python package lacks: a plane, a text texture, an overlay material,
and the homogeneous translation every placement here is built from."""

from __future__ import annotations

from typing import Any

import numpy as np


def plane(width: float, height: float) -> Any:
    import meshcat.geometry as mg

    class Plane(mg.Geometry):
        def lower(self, object_data: Any) -> dict[str, Any]:
            return {"uuid": self.uuid, "type": "PlaneGeometry", "width": width, "height": height,
                    "widthSegments": 1, "heightSegments": 1}

    return Plane()


def text(text: str, font_size: int) -> Any:
    """meshcat's canvas text texture (drawn by the browser on 256 x 256 px, black on transparent)."""
    import meshcat.geometry as mg

    return mg.GenericTexture({"type": "_text", "text": text, "font_size": font_size,
                              "font_face": "sans-serif"})


def material(colour: int = 0xFFFFFF, opacity: float = 1.0, texture: Any = None) -> Any:
    """An unlit material drawn over the scene (the panel never hides behind the robot)."""
    import meshcat.geometry as mg

    return mg.MeshBasicMaterial(color=colour, map=texture, transparent=True, opacity=opacity,
                                depthTest=False, depthWrite=False)


def translation(x: float, y: float, z: float) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T
