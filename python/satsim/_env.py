"""What GridWorldEnv and PedalEnv share beyond their C++ halves: the Gymnasium lifecycle
(render, close, unwrapped, use as a context manager), written once."""


class EnvLifecycle:
    """Mixed into an env whose C++ half has _render_rgb() and _close(), with render_mode set."""

    def render(self):
        """An RGB array (H, W, 3) uint8 of the env as it stands; None when render_mode is None."""
        if self.render_mode is None:
            return None
        return self._render_rgb()

    def close(self):
        """Releases the renderer (an OSMesa context); the env can still be reset and stepped."""
        self._close()

    @property
    def unwrapped(self):
        return self

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False
