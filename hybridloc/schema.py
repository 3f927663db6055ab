"""The one configuration schema of every command and of ``HybridLocalizer.from_config``.

A config file is a YAML mapping with any of these sections (all optional)::

    mcl:     # hybridloc.mcl.MCLParams: the particle filter (methods mcl, hybrid, hybrid-nogate)
    amcl:    # hybridloc.mcl.MCLParams: the AMCL-style baseline (method amcl); default: the mcl section
             # with KLD sampling and augmented-MCL injection switched on
    hybrid:  # hybridloc.hybrid.HybridParams: gate, init, network, injection, switch, move, status
    sim:     # hybridloc.sim.recorder.SimParams: the simulated robot (hybridloc simulate)
    net:     # hybridloc.net.params.NetParams: a network configuration (hybridloc train)

Every shipped file in ``configs/`` is such a file, so any of them is accepted by ``replay``,
``kidnap``, ``train``, ``simulate`` and the Python API (a command uses the sections it needs and the
defaults for the others). An unknown section or field is a :class:`~hybridloc.errors.ConfigError`
naming the file and the key.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

from hybridloc.config import load_params, params_to_dict, read_yaml
from hybridloc.errors import ConfigError
from hybridloc.hybrid.params import HybridParams
from hybridloc.mcl import MCLParams

__all__ = ["Config", "SECTIONS", "load_config", "config_to_dict", "default_config_path", "amcl_from_mcl"]

SECTIONS = ("mcl", "amcl", "hybrid", "sim", "net")


def default_config_path() -> Path:
    """The shipped default of the localization commands: ``configs/hybrid/default.yaml``."""
    from hybridloc.resources import resource_path

    return resource_path("configs", "hybrid/default.yaml")


def amcl_from_mcl(mcl: MCLParams) -> MCLParams:
    """The AMCL-style baseline from an MCL configuration: KLD sampling and augmented injection on."""
    return dataclasses.replace(mcl, augmented=dataclasses.replace(mcl.augmented, enabled=True),
                               kld=dataclasses.replace(mcl.kld, enabled=True))


@dataclass
class Config:
    """A loaded configuration (see the module docstring).

    Attributes:
        mcl, hybrid: always present (defaults where the file has no section).
        amcl, sim, net: None where the file has no such section.
        source: the file it came from ('defaults' or 'mapping' otherwise), for messages.
    """

    mcl: MCLParams = field(default_factory=MCLParams)
    hybrid: HybridParams = field(default_factory=HybridParams)
    amcl: MCLParams | None = None
    sim: object | None = None
    net: object | None = None
    source: str = "defaults"

    def amcl_params(self) -> MCLParams:
        """The parameters of the ``amcl`` method: the ``amcl`` section, or :func:`amcl_from_mcl` of ``mcl``."""
        return self.amcl if self.amcl is not None else amcl_from_mcl(self.mcl)

    def require(self, section: str):
        """The section's parameters, or a ConfigError naming the file when it has none."""
        v = getattr(self, section)
        if v is None:
            raise ConfigError(f"{self.source}: needs a '{section}:' section")
        return v


def _section_class(name: str):
    if name == "sim":
        from hybridloc.sim.recorder import SimParams

        return SimParams
    if name == "net":
        from hybridloc.net.params import NetParams

        return NetParams
    return {"mcl": MCLParams, "amcl": MCLParams, "hybrid": HybridParams}[name]


def load_config(config=None) -> Config:
    """A :class:`Config` from a YAML path, a mapping of sections, a Config (returned as is), or None
    (the shipped ``configs/hybrid/default.yaml``)."""
    if isinstance(config, Config):
        return config
    if config is None:
        config = default_config_path()
    if isinstance(config, (str, Path)):
        doc, source = read_yaml(config), str(config)
    elif isinstance(config, dict):
        doc, source = config, "mapping"
    else:
        raise ConfigError(f"config: expected a YAML path, a mapping or a Config, got {type(config).__name__}")
    unknown = sorted(set(doc) - set(SECTIONS))
    if unknown:
        raise ConfigError(f"{source}: unknown section(s) {unknown}; expected any of {list(SECTIONS)}")
    kw = {}
    for name, data in doc.items():
        if data is None:
            data = {}
        if not isinstance(data, dict):
            raise ConfigError(f"{source}: section '{name}' must be a mapping, got {type(data).__name__}")
        kw[name] = load_params(_section_class(name), data, where=f"{source}: {name}")
    return Config(**kw, source=source)


def config_to_dict(cfg: Config) -> dict:
    """The sections of ``cfg`` as plain mappings (sections that are None left out), ready for YAML."""
    return {name: params_to_dict(getattr(cfg, name)) for name in SECTIONS if getattr(cfg, name) is not None}
