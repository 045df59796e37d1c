"""carebook — an open workbook for dementia-care robotics.

Two published systems rebuilt on one simulated home:

* adaptive care protocols as contingent PDDL domains, planned into conditional plan
  trees and customised by caregivers through a questionnaire (seed 000);
* RAMCIP's medication-intake pipeline: a POMDP decision maker over levels of robot
  alert driving a task planner over navigation, manipulation and perception skills
  (seed 001).

Heavy libraries (pybullet, pinocchio, pomdp_py, ipywidgets, meshcat, matplotlib) are
imported only inside the rooms that need them, so ``import carebook`` stays light.
"""

from __future__ import annotations

import os
import sys

from carebook.resources import asset_path, data_root, pddl_path

__all__ = ["__version__", "asset_path", "data_root", "pddl_path", "running_as_test"]
__version__ = "0.1.0"


def running_as_test() -> bool:
    """Return True when code runs under the test suite rather than for a person.

    Notebooks use it to shrink work (fewer episodes, smaller grids) under nbval while
    still running every cell.  ``make test`` sets ``CAREBOOK_TEST=1`` for the notebook
    kernels; plain pytest is detected from ``sys.modules``.
    """
    flag = os.environ.get("CAREBOOK_TEST", "").strip().lower()
    if flag in {"1", "true", "yes"}:
        return True
    if flag in {"0", "false", "no"}:
        return False
    return "pytest" in sys.modules
