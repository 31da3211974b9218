# SPDX-License-Identifier: GPL-3.0-or-later
"""A PEP 517 / PEP 660 build backend for this pure-Python package, on the
standard library alone.

Why not setuptools: pip's build isolation would fetch it from a package
index (there is none here), and setuptools writes build/ and *.egg-info into
the source tree. This backend needs nothing installed and writes only the
wheel (or sdist) pip asks for, into the directory pip names. A wheel is a
zip archive of the package, its metadata and a RECORD of hashes (PEP 427)."""
import base64
import hashlib
import io
import os
import re
import tarfile
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PACKAGE = "granulargas"
TAG = "py3-none-any"


def _project():
    """The [project] table of pyproject.toml."""
    with open(os.path.join(ROOT, "pyproject.toml"), "rb") as f:
        data = f.read()
    try:
        import tomllib
    except ImportError:  # Python < 3.11: the few keys used, read plainly
        text = data.decode()
        table = text.split("[project]", 1)[1].split("\n[", 1)[0]
        return {"name": re.search(r'^name = "(.*)"', table, re.M).group(1),
                "version": re.search(r'^version = "(.*)"', table, re.M).group(1),
                "description": re.search(r'^description = "(.*)"', table, re.M).group(1),
                "requires-python": re.search(r'^requires-python = "(.*)"', table, re.M).group(1),
                "license": {"text": re.search(r'license = \{text = "(.*)"\}', table).group(1)},
                "dependencies": re.findall(r'"([^"]+)"', re.search(r"^dependencies = \[(.*)\]", table,
                                                                    re.M).group(1))}
    return tomllib.loads(data.decode())["project"]


def _metadata(p):
    lines = ["Metadata-Version: 2.1", f"Name: {p['name']}", f"Version: {p['version']}",
             f"Summary: {p['description']}", f"License: {p['license']['text']}",
             f"Requires-Python: {p['requires-python']}"]
    lines += [f"Requires-Dist: {d}" for d in p.get("dependencies", [])]
    return "\n".join(lines) + "\n"


def _package_files():
    """(path in the archive, absolute path) of every file of the package."""
    out = []
    for folder, dirs, files in os.walk(os.path.join(ROOT, PACKAGE)):
        dirs[:] = sorted(d for d in dirs if d != "__pycache__")
        for name in sorted(files):
            if name.endswith(".py") or name == "py.typed":
                full = os.path.join(folder, name)
                out.append((os.path.relpath(full, ROOT).replace(os.sep, "/"), full))
    return out


def _digest(data):
    return "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()


def _wheel(directory, contents):
    """Writes a wheel of `contents` (archive path -> bytes) with its
    dist-info; returns its file name."""
    p = _project()
    dist = f"{p['name']}-{p['version']}.dist-info"
    contents = dict(contents)
    contents[f"{dist}/METADATA"] = _metadata(p).encode()
    contents[f"{dist}/WHEEL"] = (f"Wheel-Version: 1.0\nGenerator: granulargas _build/backend.py\n"
                                 f"Root-Is-Purelib: true\nTag: {TAG}\n").encode()
    record = "".join(f"{path},{_digest(data)},{len(data)}\n" for path, data in contents.items())
    contents[f"{dist}/RECORD"] = (record + f"{dist}/RECORD,,\n").encode()
    name = f"{p['name']}-{p['version']}-{TAG}.whl"
    with zipfile.ZipFile(os.path.join(directory, name), "w", zipfile.ZIP_DEFLATED) as z:
        for path, data in contents.items():
            info = zipfile.ZipInfo(path, date_time=(2026, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, data)
    return name


def get_requires_for_build_wheel(config_settings=None):
    return []


def get_requires_for_build_sdist(config_settings=None):
    return []


def get_requires_for_build_editable(config_settings=None):
    return []


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    files = {}
    for path, full in _package_files():
        with open(full, "rb") as f:
            files[path] = f.read()
    return _wheel(wheel_directory, files)


def build_editable(wheel_directory, config_settings=None, metadata_directory=None):
    """A wheel whose .pth file puts this source folder on sys.path."""
    return _wheel(wheel_directory, {f"{PACKAGE}.pth": (ROOT + "\n").encode()})


def build_sdist(sdist_directory, config_settings=None):
    p = _project()
    base = f"{p['name']}-{p['version']}"
    name = f"{base}.tar.gz"
    with tarfile.open(os.path.join(sdist_directory, name), "w:gz") as tar:
        for rel in ["pyproject.toml", "_build/backend.py"] + [path for path, _ in _package_files()]:
            tar.add(os.path.join(ROOT, rel), arcname=f"{base}/{rel}")
        info = tarfile.TarInfo(f"{base}/PKG-INFO")
        data = _metadata(p).encode()
        info.size = len(data)
        tar.addfile(info, io.BytesIO(data))
    return name
