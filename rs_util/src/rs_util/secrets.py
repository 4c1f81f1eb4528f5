"""Passwords in URLs are never shown: ``user:secret@host`` becomes ``user:***@host``.

`mask_secrets` masks every URL-like text in a message, whatever its scheme and even with
the scheme mistyped (``postgresql//user:secret@host``, ``postgre-sql://user:secret@host``),
so that an error, a log line or an exception text never carries the password.
"""

from __future__ import annotations

import re

MASK = "***"
_USER_PASSWORD = re.compile(r"(?P<head>//[^\s/:@'\"]*):(?P<password>[^\s@/'\"]+)@")
"""``//user:password@`` (the part of a URL before the host)."""
_NO_SLASHES = re.compile(r"(?P<head>\b[\w.+-]+):(?P<password>[^\s@/'\":]+)@(?=[\w.\[-])")
"""``user:password@host`` without the slashes (a URL whose ``//`` was left out)."""


def mask_secrets(text: str) -> str:
    """``text`` with the password of every URL in it replaced by ``***``."""
    text = _USER_PASSWORD.sub(lambda m: f"{m['head']}:{MASK}@", text)
    return _NO_SLASHES.sub(
        lambda m: m[0] if m["password"] == MASK else f"{m['head']}:{MASK}@", text
    )


def has_secret(text: str) -> bool:
    """Does ``text`` hold a URL with a password?"""
    return mask_secrets(text) != text
