"""Output folders nblib's writers may write: never a user's data, never the sources.

Every command that writes a folder (``python -m nblib figures --out``,
``tools/build_book.py --out``, ``tools/nbtool.py student --out``) goes through
:func:`replace_dir` -- one set of rules, here in the package because the
installed command cannot import ``tools/``:

* ``--out`` must not be a symbolic link or a file, must not be the package
  or, in a checkout, one of the sources (the repository root, ``notebooks/``,
  ``nblib/``, ``tools/``, ``tests/``, ``book/``, ``benchmarks/``, ``binder/``,
  ``.git``) or lie inside one, and must not be ``$HOME``, ``/`` or a folder
  that contains any of these;
* an existing folder is used only when it is empty or is an earlier output of
  the same command, untouched since: each leaves a marker file
  ``.nblib-build`` (JSON: the command's name and every file and folder it
  made, with each file's size and SHA-256), and a folder holding anything else
  (a file added, changed, or a marker of another command) is refused;
* the new output is built in a temporary folder *beside* ``--out`` and put in
  place by two renames (old aside, new in), so an interrupted or failed run
  leaves the previous output as it was.  A run killed between the two
  renames leaves the old output as ``.NAME.TOOL-old-*`` beside it;
* deleting is as narrow as writing: the earlier output goes entry by entry,
  only what its marker lists and only unchanged (:func:`remove_own`), and a
  failed run removes only the temporary folder it made itself.

Refusals raise :class:`OutDirError` (a ``ValueError``) with one line that
names the option, the path and what was expected; the commands print it and
exit with status 2.

Examples
--------
>>> import tempfile, pathlib
>>> base = pathlib.Path(tempfile.mkdtemp())
>>> out = replace_dir(base / "site", "demo", lambda tmp: (tmp / "a.txt").write_text("made"))
>>> sorted(p.name for p in out.iterdir())
['.nblib-build', 'a.txt']
>>> (base / "mine").mkdir(); _ = (base / "mine" / "thesis.tex").write_text("keep")
>>> replace_dir(base / "mine", "demo", lambda tmp: None)
Traceback (most recent call last):
...
nblib._outdir.OutDirError: --out ... holds 1 entry (thesis.tex) that demo did not make; choose a new or empty folder
"""

from __future__ import annotations

import hashlib
import json
import os
import secrets
import stat
import tempfile
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

StrPath = str | os.PathLike[str]
"""A path as the commands take it: a string or a path object."""
MARKER = ".nblib-build"
PACKAGE = Path(__file__).resolve().parent
# the repository when the package runs from a checkout (the tools always do); None when installed
ROOT: Path | None = (
    PACKAGE.parent if (PACKAGE.parent / "pyproject.toml").is_file() else None
)
SOURCES = (
    "notebooks",
    "nblib",
    "tools",
    "tests",
    "book",
    "benchmarks",
    "binder",
    ".git",
)


class OutDirError(ValueError):
    """An output folder the tool must not write (one line: option, path, reason)."""


def _sha256(path: StrPath) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def inventory(folder: StrPath) -> dict[str, Any]:
    """``{"dirs": [...], "files": {relpath: [size, sha256]}}`` of everything below ``folder``.

    Symbolic links are listed as files with size -1 (a tool never makes one, so
    a folder holding one is never taken for the tool's own).
    """
    folder = Path(folder)
    dirs, files = [], {}
    for path in sorted(folder.rglob("*")):
        rel = path.relative_to(folder).as_posix()
        if rel == MARKER:
            continue
        if path.is_dir() and not path.is_symlink():
            dirs.append(rel)
        else:
            files[rel] = _meta(path)
    return {"dirs": dirs, "files": files}


def _meta(path: Path) -> list[Any]:
    """A file's ``[size, sha256]`` as the marker records it; a symbolic link's ``[-1, target]``."""
    if path.is_symlink():
        return [-1, os.readlink(path)]
    return [path.stat().st_size, _sha256(path)]


def write_marker(folder: StrPath, tool: str) -> None:
    """Record in ``folder/.nblib-build`` that ``tool`` made everything now in ``folder``."""
    record = {"tool": tool, **inventory(folder)}
    (Path(folder) / MARKER).write_text(
        json.dumps(record, indent=0, sort_keys=True) + "\n", encoding="utf-8"
    )


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _sources(root: Path | None) -> list[Path]:
    """The folders never written nor written into: the package, and a checkout's sources."""
    paths = [PACKAGE] + ([] if root is None else [root / name for name in SOURCES])
    return [p.resolve() for p in paths]


def _protected(root: Path | None) -> list[Path]:
    """The folders never written and never contained in an output: the sources, the checkout,
    ``$HOME`` and ``/``."""
    paths = ([] if root is None else [root]) + [Path.home(), Path("/")]
    return _sources(root) + [p.resolve() for p in paths]


def _describe(names: list[str], total: int) -> str:
    shown = ", ".join(names[:3]) + (", ..." if total > 3 else "")
    return f"{total} entr{'y' if total == 1 else 'ies'}" + (
        f" ({shown})" if shown else ""
    )


def check_out(
    out: StrPath, tool: str, option: str = "--out", root: StrPath | None = None
) -> Path:
    """The resolved ``out`` when ``tool`` may (re)write it; :class:`OutDirError` otherwise.

    Nothing is created or changed.
    """
    if not isinstance(out, (str, os.PathLike)):
        raise TypeError(
            f"{option} must be a path (str or Path), got {type(out).__name__}"
        )
    text = os.fspath(out)
    if text.strip() == "":
        raise OutDirError(f"{option} is empty; expected a folder")
    plain = Path(text.rstrip("/") or "/")
    if plain.is_symlink():
        raise OutDirError(
            f"{option} {text!r} is a symbolic link; give the real folder (a link is never followed "
            f"or replaced)"
        )
    if plain.exists() and not plain.is_dir():
        raise OutDirError(
            f"{option} {text!r} exists and is not a folder (a file is never overwritten)"
        )
    resolved = plain.resolve()
    root = ROOT if root is None else Path(root)
    sources = _sources(root)
    protected = _protected(root)
    if resolved in protected:
        raise OutDirError(
            f"{option} {text!r} is {resolved} itself, a source or home folder; "
            f"expected a new folder such as site/, student/ or figures-out/"
        )
    for source in protected:
        if source != Path("/") and source.is_relative_to(resolved):
            raise OutDirError(
                f"{option} {text!r} contains {source}; expected a new folder of its own"
            )
    for source in sources:
        if resolved.is_relative_to(source):
            raise OutDirError(
                f"{option} {text!r} is inside the sources ({source}); expected a folder outside them"
            )
    parent = resolved
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise OutDirError(
            f"{option} {text!r} is below {str(parent)!r}, which is a file, not a folder"
        )
    if not os.access(parent, os.W_OK | os.X_OK):
        raise OutDirError(
            f"{option} {text!r}: the folder {str(parent)!r} is not writable"
        )
    if resolved.is_dir():
        _check_own(resolved, tool, option, text)
    return resolved


def _check_own(folder: Path, tool: str, option: str, text: str) -> None:
    entries = sorted(p.name for p in folder.iterdir())
    if not entries:
        return
    if MARKER not in entries:
        raise OutDirError(
            f"{option} {text!r} holds {_describe(entries, len(entries))} that {tool} did not make; "
            f"choose a new or empty folder"
        )
    dirs, files = _read_marker(folder, tool, option, text)
    now = inventory(folder)
    foreign = [d for d in now["dirs"] if d not in dirs]
    foreign += [f for f, meta in now["files"].items() if files.get(f) != meta]
    if foreign:
        foreign.sort()
        raise OutDirError(
            f"{option} {text!r} holds {_describe(foreign, len(foreign))} added or changed since "
            f"{tool} wrote it; move them away or choose another folder"
        )


def _read_marker(
    folder: Path, tool: str, option: str, text: str
) -> tuple[set[str], dict[str, Any]]:
    """The folders and files ``tool``'s marker in ``folder`` lists; :class:`OutDirError` if it is not one."""
    marker = folder / MARKER
    if marker.is_symlink() or not marker.is_file():
        foreign = sorted(p.name for p in folder.iterdir() if p.name != MARKER)
        raise OutDirError(
            f"{option} {text!r} holds {_describe(foreign, len(foreign))} that {tool} did not make; "
            f"choose a new or empty folder"
        )
    try:
        record = json.loads(marker.read_text(encoding="utf-8"))
        made_by, dirs, files = (
            record["tool"],
            set(record["dirs"]),
            dict(record["files"]),
        )
    except (ValueError, KeyError, TypeError, OSError):
        raise OutDirError(
            f"{option} {text!r}: its {MARKER} is unreadable, so what it holds may not be {tool}'s; "
            f"choose a new or empty folder"
        ) from None
    if made_by != tool:
        raise OutDirError(
            f"{option} {text!r} was made by {made_by}, not by {tool}; choose another folder"
        )
    return dirs, files


def remove_own(folder: StrPath, tool: str) -> list[str]:
    """Delete from ``folder`` what ``tool``'s marker lists, and nothing else; return what stayed.

    The folder is walked without following links (so nothing outside it is
    reached, whatever the marker says).  A file or link is removed only if it
    still has the size and SHA-256 (a link: the target) the marker recorded,
    checked just before it goes; a folder only if the marker lists it and it
    is empty by then (deepest first); the marker and ``folder`` itself last.
    Anything added or changed since the marker was written stays, with the
    folders that hold it.  A folder without ``tool``'s readable marker is left
    whole (its entries are returned).

    >>> import tempfile, pathlib
    >>> out = replace_dir(pathlib.Path(tempfile.mkdtemp()) / "o", "demo",
    ...                   lambda d: [(d / n).write_text(n) for n in ("a", "b")])
    >>> _ = (out / "mine.txt").write_text("the user's")
    >>> remove_own(out, "demo"), sorted(p.name for p in out.iterdir())
    (['mine.txt'], ['mine.txt'])
    """
    folder = Path(folder)
    try:
        dirs, files = _read_marker(folder, tool, "folder", os.fspath(folder))
    except OutDirError:
        return sorted(p.name for p in folder.iterdir())
    for here, subdirs, names in os.walk(folder, topdown=False):
        base = Path(here)
        # os.walk lists a link to a folder among the folders and does not enter it: a link, not a folder
        links = [d for d in subdirs if (base / d).is_symlink()]
        for name in names + links:
            path = base / name
            rel = path.relative_to(folder).as_posix()
            try:
                if rel in files and _meta(path) == files[rel]:
                    path.unlink()
            except OSError:
                pass  # unreadable or gone meanwhile: not provably ours, it stays
        rel = base.relative_to(folder).as_posix()
        if base != folder and rel in dirs:
            try:
                base.rmdir()
            except OSError:
                pass  # holds something it did not make
    (folder / MARKER).unlink(missing_ok=True)
    try:
        folder.rmdir()
    except (
        OSError
    ):  # what stayed: files, links and empty folders (a folder holding one is implied)
        return sorted(
            p.relative_to(folder).as_posix()
            for p in folder.rglob("*")
            if p.is_symlink() or not p.is_dir() or not any(p.iterdir())
        )
    return []


def replace_dir(
    out: StrPath,
    tool: str,
    fill: Callable[[Path], object],
    option: str = "--out",
    root: StrPath | None = None,
) -> Path:
    """Build a new ``out`` with ``fill(tmp)`` beside it, then swap it in; return ``out`` (a Path).

    ``fill`` writes everything into the empty folder ``tmp``; its return value
    is ignored.  The old ``out`` (an earlier output of ``tool``, checked again
    just before the swap) is removed only after the new one is in place, and
    only what its marker lists (:func:`remove_own`: a file the user put there in
    between stays, in the folder set aside beside ``out``, with a warning); if
    ``fill`` fails, ``tmp`` and any parent folders created for ``out`` are
    removed and ``out`` is left as it was.
    """
    out = check_out(out, tool, option, root)
    missing, parent = [], out.parent
    while not parent.exists():
        missing.append(parent)
        parent = parent.parent
    created = []
    tmp = old = made = None
    try:
        for folder in reversed(missing):
            folder.mkdir()
            created.append(folder)
        tag = tool.replace(" ", "-").replace("/", "-")
        tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.{tag}-new-", dir=out.parent))
        made = os.stat(
            tmp
        )  # this very folder (device, inode): removed on failure, nothing else
        fill(
            tmp
        )  # into mkdtemp's private 0700 folder: no other user can put anything there meanwhile
        os.chmod(tmp, 0o777 & ~_umask())  # 0700 would hide a site from its web server
        write_marker(tmp, tool)
        check_out(
            out, tool, option, root
        )  # nothing of the user's appeared there meanwhile
        if out.exists():
            old = out.parent / f".{out.name}.{tag}-old-{secrets.token_hex(4)}"
            os.rename(out, old)
        os.rename(tmp, out)
        tmp = None
    except BaseException as exc:
        if old is not None and old.exists() and not out.exists():
            os.rename(old, out)  # put the earlier output back
            old = None
        if tmp is not None:
            _remove_made_folder(tmp, made)
        for folder in reversed(
            created
        ):  # the parents made above: removed only if still empty
            try:
                folder.rmdir()
            except OSError:
                pass  # something else was put there meanwhile: it stays
        if isinstance(exc, OSError) and not isinstance(exc, OutDirError):
            raise OutDirError(
                f"{option} {os.fspath(out)!r}: cannot write: {exc.strerror or exc}"
            ) from None
        raise
    if old is not None:
        # the earlier output, aside: what its marker lists goes, anything else stays there
        left = remove_own(old, tool)
        if left:
            warnings.warn(
                f"kept {old}: it holds {_describe(left, len(left))} that {tool} did not make",
                stacklevel=2,
            )
    return out


_NO_FOLLOW = os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW


def _remove_made_folder(path: Path, made: os.stat_result | None) -> None:
    """Remove the temporary folder a failed run made (``made``: its ``os.stat`` from mkdtemp).

    The folder is opened without following a link and checked, on the open descriptor, to be that
    very folder (device and inode); its contents are then removed through descriptors only, never
    following a link, so a folder swapped in at ``path`` or reached through a link is never entered.
    Only this run's user could write into it (mkdtemp's 0700, kept until the swap). ``path`` itself
    goes last, and only while it is still that folder and empty.
    """
    try:
        fd = os.open(path, _NO_FOLLOW)
    except OSError:
        return  # gone, or a link or file now: not ours to touch
    try:
        if not _same_folder(os.fstat(fd), made):
            return
        _empty(fd)
    finally:
        os.close(fd)
    try:
        if _same_folder(os.lstat(path), made):
            os.rmdir(path)  # refuses a folder that holds anything
    except OSError:
        pass


def _empty(fd: int) -> None:
    """Remove everything in the open folder ``fd``: links and files unlinked, folders emptied first."""
    for entry in list(os.scandir(fd)):
        try:
            if entry.is_dir(follow_symlinks=False):
                sub = os.open(entry.name, _NO_FOLLOW, dir_fd=fd)
                try:
                    _empty(sub)
                finally:
                    os.close(sub)
                os.rmdir(entry.name, dir_fd=fd)
            else:
                os.unlink(entry.name, dir_fd=fd)
        except OSError:
            pass  # what cannot go stays (and keeps its folder)


def _same_folder(now: os.stat_result, made: os.stat_result | None) -> bool:
    """``now`` (an ``fstat``/``lstat``) is the folder whose ``os.stat`` was ``made``, not a link or a swap."""
    return (
        made is not None
        and stat.S_ISDIR(now.st_mode)
        and (now.st_dev, now.st_ino) == (made.st_dev, made.st_ino)
    )
