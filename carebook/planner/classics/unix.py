"""Unix: find a file in a directory tree and move it to the root (Contingent-FF).

Hoffmann & Brafman 2005 (after Petrick & Bacchus): a file is in one directory of a
complete binary tree of depth D, not the root; the agent changes directory one level
up or down, lists the current directory (senses whether the file is there) and moves
the file from the current directory to the root.  ``2^(D+1) - 2`` worlds; the plan
walks the tree depth-first, so it has one leaf per directory.
"""

from __future__ import annotations

UNIX_DOMAIN = """
(define (domain unix)
  (:requirements :strips :typing)
  (:types dir)
  (:predicates (parent ?up ?down - dir) (in_dir ?d - dir) (file_in ?d - dir)
               (is_root ?d - dir) (file_in_root))
  (:action cd_down
    :parameters (?from ?to - dir)
    :precondition (and (in_dir ?from) (parent ?from ?to))
    :effect (and (in_dir ?to) (not (in_dir ?from))))
  (:action cd_up
    :parameters (?from ?to - dir)
    :precondition (and (in_dir ?from) (parent ?to ?from))
    :effect (and (in_dir ?to) (not (in_dir ?from))))
  (:action ls
    :parameters (?d - dir)
    :precondition (in_dir ?d)
    :observe (file_in ?d))
  (:action mv_to_root
    :parameters (?d - dir)
    :precondition (and (in_dir ?d) (file_in ?d))
    :effect (and (file_in_root) (not (file_in ?d)))))
"""


def unix_problem(depth: int) -> str:
    """Directories ``dir_1`` (the root) to ``dir_<2^(D+1)-1>``, heap-numbered."""
    if depth < 1:
        raise ValueError(f"unix: the tree needs depth at least 1, got {depth}")
    last = 2 ** (depth + 1) - 1
    dirs = [f"dir_{i}" for i in range(1, last + 1)]
    parents = " ".join(f"(parent dir_{i // 2} dir_{i})" for i in range(2, last + 1))
    hidden = [f"(file_in dir_{i})" for i in range(2, last + 1)]
    where = " ".join(f"(unknown {a})" for a in hidden) + f" (oneof {' '.join(hidden)})"
    return f"""(define (problem unix_{depth}) (:domain unix)
  (:objects {" ".join(dirs)} - dir)
  (:init (in_dir dir_1) (is_root dir_1) {parents} {where})
  (:goal (file_in_root)))"""
