"""Package layout that pyproject.toml alone cannot express.

``skills/`` sits at the top of the repository because users edit it (the trees they edit are
copies written by ``manigpt-bt init DIR``); it installs as the subpackage ``manigpt_bt.skills`` so the behaviour registry imports it
by one stable name whether the project is installed or run from a checkout.
"""

from setuptools import find_packages, setup

packages = find_packages(include=["manigpt_bt", "manigpt_bt.*"])
skill_packages = ["manigpt_bt.skills"] + [f"manigpt_bt.skills.{p}" for p in find_packages("skills")]
package_dir = {"manigpt_bt": "manigpt_bt", "manigpt_bt.skills": "skills"}

setup(packages=packages + skill_packages, package_dir=package_dir)
