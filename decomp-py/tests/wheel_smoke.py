"""Run by .ci/test-all in a fresh venv holding only the built wheel and numpy, with no Rust
toolchain on the PATH: the package imports, reads a file and decomposes it."""

import pathlib
import shutil

import decomp

assert shutil.which("cargo") is None and shutil.which("rustc") is None, "a toolchain is on the PATH"
root = pathlib.Path(__file__).resolve().parents[2]
drawing = decomp.decompose(decomp.read(root / "tests" / "fixtures" / "uci" / "a_01.csv"))
assert drawing.movements >= 3 and '"segments"' in drawing.to_json()
print(f"decomp {decomp.__version__} from the wheel: {drawing!r}")
