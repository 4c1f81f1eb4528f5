"""The errors of the non-symbolic recoverer's inputs: each names what it received."""

from __future__ import annotations


class NonSymbolicError(ValueError):
    """Base of every error of the non-symbolic recoverer's inputs."""


class SnapshotError(NonSymbolicError):
    """A colour or depth image (or a feature vector) cannot be turned into features.

    ``image`` names the offending input (``"colour"``, ``"depth"`` or ``"features"``);
    ``shape`` and ``dtype`` are what was received, so a driver mismatch (``uint16``
    millimetres, a BGRA image, a transposed array) is visible in the message itself.
    """

    def __init__(
        self, message: str, image: str, shape: tuple[int, ...] | None = None, dtype: object = None
    ) -> None:
        received = f" (received shape {shape}, dtype {dtype})" if shape is not None else ""
        super().__init__(f"{image}: {message}{received}")
        self.message = message
        self.image = image
        self.shape = shape
        self.dtype = dtype

    def __reduce__(self) -> tuple[type[SnapshotError], tuple[object, ...]]:
        # Crosses process boundaries whole (the experiments compute features in workers).
        return type(self), (self.message, self.image, self.shape, self.dtype)
