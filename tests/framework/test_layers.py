"""The layering contracts of pyproject.toml hold (import-linter), and the tool does check."""
from __future__ import annotations

import os
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def _lint(config: Path) -> int:
    from importlinter.cli import lint_imports

    cwd = os.getcwd()
    os.chdir(REPO)
    try:
        return lint_imports(config_filename=str(config), no_cache=True, no_logo=True)
    finally:
        os.chdir(cwd)


def test_the_layering_contracts_are_kept():
    assert _lint(REPO / "pyproject.toml") == 0


def test_a_broken_contract_is_reported(tmp_path):
    """The API does import the DAG: a contract forbidding that must fail."""
    cfg = tmp_path / "broken.toml"
    cfg.write_text('[tool.importlinter]\nroot_packages = ["shapegrasp"]\n\n'
                   '[[tool.importlinter.contracts]]\nname = "api without dag"\ntype = "forbidden"\n'
                   'source_modules = ["shapegrasp.api"]\nforbidden_modules = ["shapegrasp.dag"]\n')
    assert _lint(cfg) != 0


def _cycle_contract() -> dict:
    import tomllib

    contracts = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["importlinter"]["contracts"]
    (contract,) = [c for c in contracts if c["type"] == "acyclic_siblings"]
    return contract


def test_the_no_cycle_contract_fails_on_a_cycle_hidden_in_a_function_deep_in_a_package(tmp_path, monkeypatch):
    """The repository's own acyclic contract (its depth, its type), pointed at a package made
    here: ``pkg.sub.report`` imports ``pkg.sub.summary`` inside a function, which imports it
    back at the top (the shape of the cycle the benchmark had). It must fail; without the
    function-local import it must pass."""
    sub = tmp_path / "cyclepkg" / "sub"
    sub.mkdir(parents=True)
    (tmp_path / "cyclepkg" / "__init__.py").write_text("")
    (sub / "__init__.py").write_text("")
    (sub / "summary.py").write_text("from .report import render\n\ndef split_key():\n    return 'dev'\n")
    report = sub / "report.py"
    report.write_text("def render():\n    from .summary import split_key\n    return split_key()\n")
    contract = _cycle_contract()
    assert contract.get("depth", 10) >= 2  # deep enough to see inside a sub-package
    cfg = tmp_path / "cycle.toml"
    cfg.write_text('[tool.importlinter]\nroot_packages = ["cyclepkg"]\n\n[[tool.importlinter.contracts]]\n'
                   f'name = "cycle"\ntype = "{contract["type"]}"\nancestors = ["cyclepkg"]\n'
                   f'depth = {contract.get("depth", 10)}\n')
    monkeypatch.syspath_prepend(str(tmp_path))
    assert _lint(cfg) != 0
    report.write_text("def render():\n    return 'dev'\n")
    assert _lint(cfg) == 0


def test_the_no_cycle_contract_covers_every_package():
    assert set(_cycle_contract()["ancestors"]) == {"shapegrasp", "shapegrasp_plugins"}
