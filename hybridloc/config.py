"""The one YAML reader for ``*Params`` dataclasses.

``load_params(cls, path_or_dict)`` builds a dataclass from a YAML file or a mapping, refusing
unknown keys and wrong types with a :class:`ConfigError` naming the file and the field.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from pathlib import Path

import yaml

from hybridloc.errors import ConfigError

__all__ = ["load_params", "params_to_dict", "read_yaml"]


def read_yaml(path) -> dict:
    """Read a YAML mapping; ConfigError naming the file if missing or malformed."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{path}: config file not found")
    try:
        d = yaml.safe_load(path.read_text())
    except yaml.YAMLError as e:
        raise ConfigError(f"{path}: malformed YAML ({str(e).splitlines()[0]})") from None
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not a UTF-8 text file") from None
    if d is None:
        return {}
    if not isinstance(d, dict):
        raise ConfigError(f"{path}: expected a mapping at the top level")
    return d


def _coerce(value, typ, where: str):
    origin = typing.get_origin(typ)
    if origin in (typing.Union, types.UnionType):  # X | None: None, or the value read as X
        args = [a for a in typing.get_args(typ) if a is not type(None)]
        if value is None and len(args) < len(typing.get_args(typ)):
            return None
        return _coerce(value, args[0], where) if len(args) == 1 else value
    if typ is float or typ == "float":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{where}: expected a number, got {value!r}")
        return float(value)
    if typ is int or typ == "int":
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{where}: expected an integer, got {value!r}")
        return int(value)
    if typ is bool or typ == "bool":
        if not isinstance(value, bool):
            raise ConfigError(f"{where}: expected true/false, got {value!r}")
        return value
    if typ is str or typ == "str":
        if not isinstance(value, str):
            raise ConfigError(f"{where}: expected a string, got {value!r}")
        return value
    if dataclasses.is_dataclass(typ):
        return load_params(typ, value, where)
    if origin in (tuple, list):
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"{where}: expected a list, got {value!r}")
        return tuple(value) if origin is tuple else list(value)
    return value


def load_params(cls, source=None, where: str | None = None, **overrides):
    """Build dataclass ``cls`` from a YAML path, a mapping or nothing (defaults), plus overrides."""
    if source is None:
        data, where = {}, where or cls.__name__
    elif isinstance(source, (str, Path)):
        data, where = read_yaml(source), str(source)
    elif isinstance(source, dict):
        data, where = dict(source), where or cls.__name__
    else:
        raise ConfigError(f"{where or cls.__name__}: expected a mapping, got {type(source).__name__}")
    data.update(overrides)
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - set(fields))
    if unknown:
        raise ConfigError(f"{where}: unknown field(s) {unknown}; known: {sorted(fields)}")
    kwargs = {k: _coerce(v, hints.get(k, typing.Any), f"{where}: field '{k}'") for k, v in data.items()}
    try:
        return cls(**kwargs)
    except ConfigError:
        raise
    except (TypeError, ValueError) as e:
        raise ConfigError(f"{where}: {e}") from None


def params_to_dict(params) -> dict:
    """Dataclass -> plain dict (tuples become lists) for YAML/JSON output."""

    def conv(v):
        if isinstance(v, tuple):
            return [conv(x) for x in v]
        if isinstance(v, dict):
            return {k: conv(x) for k, x in v.items()}
        return v

    return conv(dataclasses.asdict(params))
