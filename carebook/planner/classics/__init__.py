"""The classic contingent benchmarks, generated in Contingent-FF's dialect.

The domains Contingent-FF (Hoffmann & Brafman 2005) and CLG (Albore, Palacios & Geffner
2009) were measured on, written from their published descriptions as generators of one
size parameter, so that ``carebook bench planner --family NAME`` can grow an instance
from trivial to beyond what either planner solves in a minute, and the same files can
be given to Contingent-FF (``--against-cff``).  Each module's docstring says what the
size means and how each domain was modelled.

Every family here uses only what both planners read: typed STRIPS, negative
preconditions and goals, ``forall``/``when`` effects, sensing actions of one atom
(``:observe``) and ``unknown``/``oneof`` in ``:init``.  Where a published version
senses a fact an effect of the same action sets (CLG's localize), the generator splits
it in two actions -- one sets the reading, one observes it -- so both planners agree on
its meaning.
"""

from __future__ import annotations

from carebook.planner.classics.bombs import (
    BTCS_DOMAIN,
    EBTCS_DOMAIN,
    MEDPKS_DOMAIN,
    btcs_problem,
    ebtcs_problem,
    medpks_problem,
)
from carebook.planner.classics.grids import (
    COLORBALLS_DOMAIN,
    DOORS_DOMAIN,
    GRID_DOMAIN,
    WUMPUS_DOMAIN,
    colorballs_problem,
    doors_problem,
    grid_problem,
    localize_domain,
    localize_problem,
    wumpus_problem,
)
from carebook.planner.classics.unix import UNIX_DOMAIN, unix_problem
from carebook.planner.families import Family

CLASSICS: dict[str, Family] = {
    "btcs": Family("btcs", "packages", BTCS_DOMAIN, btcs_problem),
    "ebtcs": Family("ebtcs", "packages", EBTCS_DOMAIN, ebtcs_problem, lambda n: n),
    "medpks": Family("medpks", "illnesses", MEDPKS_DOMAIN, medpks_problem),
    "doors": Family("doors", "side", DOORS_DOMAIN, doors_problem),
    "localize": Family("localize", "side", localize_domain(), localize_problem),
    "colorballs": Family("colorballs", "balls", COLORBALLS_DOMAIN, colorballs_problem),
    "wumpus": Family("wumpus", "side", WUMPUS_DOMAIN, wumpus_problem),
    "grid": Family("grid", "side", GRID_DOMAIN, grid_problem),
    "unix": Family("unix", "depth", UNIX_DOMAIN, unix_problem),
}

__all__ = ["CLASSICS"]
