"""Package layout: ./plugins installs as `shapegrasp_plugins`.

The built-in stage implementations sit in the top-level folder `plugins/` (the design's
layout), but a generic top-level name like `plugins` must not be claimed in
site-packages, so the folder is mapped to the package `shapegrasp_plugins`.
"""
from setuptools import find_packages, setup

packages = find_packages(include=["shapegrasp", "shapegrasp.*"])
packages += ["shapegrasp_plugins"] + [f"shapegrasp_plugins.{p}" for p in find_packages("plugins")]

setup(
    packages=packages,
    package_dir={"shapegrasp_plugins": "plugins"},
    package_data={"shapegrasp": ["data/**/*", "prompts/*", "reasoning/*.yaml", "objects/data/*", "bench/data/*", "sim/assets/**/*"]},
    include_package_data=True,
)
