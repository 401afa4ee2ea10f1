"""environment.yml (conda / Binder) must stay in step with pyproject.toml (pip)."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import pytest

yaml = pytest.importorskip("yaml", reason="pyyaml is in the test extra: pip install -e '.[test]'")

ROOT = Path(__file__).resolve().parents[1]


def _name(requirement: str) -> str:
    """'pyvista[jupyter]>=0.44' -> 'pyvista' (PEP 503 normalised)."""
    name = re.split(r"[\[<>=!~; ]", requirement.strip(), maxsplit=1)[0]
    return re.sub(r"[-_.]+", "-", name).lower()


def _pyproject_requirements() -> dict[str, str]:
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())
    reqs = list(data["project"]["dependencies"])
    for extra in data["project"]["optional-dependencies"].values():
        reqs.extend(extra)
    return {_name(r): r for r in reqs}


def _environment_requirements() -> dict[str, str]:
    env = yaml.safe_load((ROOT / "environment.yml").read_text())
    out: dict[str, str] = {}
    for dep in env["dependencies"]:
        if isinstance(dep, dict):
            for pip_req in dep.get("pip", []):
                if not pip_req.startswith("-e"):
                    out[_name(pip_req)] = pip_req
        else:
            out[_name(dep)] = dep
    out.pop("python", None)
    out.pop("pip", None)
    return out


def test_every_pyproject_dependency_is_in_environment_yml():
    missing = set(_pyproject_requirements()) - set(_environment_requirements())
    assert not missing, f"add to environment.yml: {sorted(missing)}"


def test_environment_yml_has_nothing_pyproject_lacks():
    extra = set(_environment_requirements()) - set(_pyproject_requirements())
    assert not extra, f"environment.yml lists packages pyproject.toml does not: {sorted(extra)}"


def test_lower_bounds_agree():
    py, env = _pyproject_requirements(), _environment_requirements()
    for name in py.keys() & env.keys():
        lo_py = re.search(r">=\s*([\w.]+)", py[name])
        lo_env = re.search(r">=\s*([\w.]+)", env[name])
        assert (lo_py and lo_py.group(1)) == (lo_env and lo_env.group(1)), (
            f"{name}: pyproject says {py[name]!r}, environment.yml says {env[name]!r}"
        )


def test_environment_installs_the_package_itself():
    env = yaml.safe_load((ROOT / "environment.yml").read_text())
    pip_section = next(d["pip"] for d in env["dependencies"] if isinstance(d, dict))
    assert "-e ." in pip_section


def test_make_installs_every_extra():
    """`make test` needs them all (the classroom extra: tests/test_classroom.py runs nbgrader)."""
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())
    install = [ln for ln in (ROOT / "Makefile").read_text().splitlines() if "pip install" in ln]
    assert install, "no pip install line in the Makefile"
    m = re.search(r"-e\s+'?\.\[([\w,-]+)\]", install[0])
    assert m, install[0]
    assert set(m.group(1).split(",")) == set(data["project"]["optional-dependencies"]), install[0]
