"""How a refusal names its place: ``file: owner <tag attr="value">: message``.

:class:`_Where` carries the file as given and the owner (``link 'arm_2'``)
down the checks and collects their warnings; :func:`_show` puts any text
taken from the file on one printable line.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Callable
from typing import NamedTuple

from vmpin.errors import InvalidModel


def _show(text: object, width: int | None = 60) -> str:
    """``text`` on one line, control characters escaped, cut to ``width``."""
    s = str(text)
    if width is not None and len(s) > width:
        s = s[: width - 3] + "..."
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii")
                   for c in s)


def _name(text: str | None) -> str:
    return f"'{_show(text)}'" if text is not None else "(unnamed)"


class _Where(NamedTuple):
    """Where a value sits: the file as given and its owner (``link 'arm_2'``).

    ``notes`` collects the warnings of one validation, shared by all places.
    """

    file: str
    owner: str
    notes: list[tuple[str, type[Warning]]]

    def at(self, owner: str) -> _Where:
        return self._replace(owner=owner)

    def warn(self, tags: str, message: str, category: type[Warning]) -> None:
        self.notes.append((f"{self.file}: {f'{self.owner} {tags}'.strip()}: {message}", category))

    def fail(self, tags: str | Callable[[], str], message: str,
             value: object = None) -> InvalidModel:
        """The error for ``tags`` (a string, or a callable building it only now)."""
        if callable(tags):
            tags = tags()
        element = f"{self.owner} {tags}".strip()
        return InvalidModel(message, file=self.file, element=element, value=value)


def _tag(elem: ET.Element, attr: str | None = None) -> str:
    """``<mass value="-3">`` for an attribute, ``<mass>`` for the element."""
    if attr is None:
        return f"<{elem.tag}>"
    return f'<{elem.tag} {attr}="{_show(elem.get(attr, ""), 40)}">'
