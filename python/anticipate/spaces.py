"""Small Box, Discrete and Dict spaces with Gymnasium's interface (low, high, shape,
dtype, sample(), contains(), seed()). Where Gymnasium is importable the environments
use gymnasium.spaces instead (make_box, make_discrete, make_dict)."""
import numpy as np

try:  # Gymnasium is not a Debian package; use it when the user has it
    import gymnasium.spaces as _gym_spaces
except ImportError:  # pragma: no cover - depends on the machine
    _gym_spaces = None


class Box:
    """Values in [low, high] (closed), elementwise, of a fixed shape and dtype."""

    def __init__(self, low, high, dtype=np.float64, seed=0):
        self.dtype = np.dtype(dtype)
        self.low = np.array(low, dtype=self.dtype)
        self.high = np.array(high, dtype=self.dtype)
        if self.low.shape != self.high.shape:
            raise ValueError(f"Box: low has shape {self.low.shape}, high {self.high.shape}")
        if np.any(self.low > self.high):
            raise ValueError(f"Box: low {self.low} above high {self.high}")
        self.shape = self.low.shape
        self.seed(seed)

    def seed(self, seed=None):
        # Deterministic by default: sample() draws from a generator seeded here.
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        if np.issubdtype(self.dtype, np.integer):
            return self.np_random.integers(self.low, self.high, endpoint=True).astype(self.dtype)
        return self.np_random.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


class Discrete:
    """Integers 0 .. n-1."""

    def __init__(self, n, seed=0):
        if n < 1:
            raise ValueError(f"Discrete: n must be >= 1, got {n}")
        self.n = int(n)
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self.seed(seed)

    def seed(self, seed=None):
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        return np.int64(self.np_random.integers(self.n))

    def contains(self, x):
        try:
            v = int(x)
        except (TypeError, ValueError):
            return False
        return v == x and 0 <= v < self.n

    __contains__ = contains

    def __repr__(self):
        return f"Discrete({self.n})"


class Dict:
    """A dict of named subspaces."""

    def __init__(self, spaces, seed=0):
        self.spaces = dict(spaces)
        self.seed(seed)

    def seed(self, seed=None):
        for i, s in enumerate(self.spaces.values()):
            s.seed(None if seed is None else seed + i)
        return [seed]

    def sample(self):
        return {k: s.sample() for k, s in self.spaces.items()}

    def contains(self, x):
        return isinstance(x, dict) and x.keys() == self.spaces.keys() and all(
            self.spaces[k].contains(v) for k, v in x.items())

    __contains__ = contains

    def __getitem__(self, key):
        return self.spaces[key]

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k}: {s}" for k, s in self.spaces.items()) + ")"


def make_box(low, high, dtype=np.float64, seed=0):
    if _gym_spaces is not None:
        return _gym_spaces.Box(np.asarray(low, dtype), np.asarray(high, dtype), dtype=dtype, seed=seed)
    return Box(low, high, dtype, seed)


def make_discrete(n, seed=0):
    if _gym_spaces is not None:
        return _gym_spaces.Discrete(n, seed=seed)
    return Discrete(n, seed)


def make_dict(spaces, seed=0):
    if _gym_spaces is not None:
        return _gym_spaces.Dict(spaces, seed=seed)
    return Dict(spaces, seed)
