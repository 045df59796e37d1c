"""Plan pictures that fit and read (issue 16, item 3): short plain labels with the full
action in the tooltip, SVG that scales to the output width, shared steps placed without
crossing edges, and exports for graphviz and networkx."""

from __future__ import annotations

import re
from itertools import pairwise

import pytest

from carebook.knowledge.customise import customise
from carebook.planner import PlanGraph, PlanNode
from carebook.planner.wording import Wording
from carebook.ui.plan_figure import MAX_WIDTH, crossings, layout, plan_picture


def shared_step() -> PlanGraph:
    """Look; if seen ask, else call; a yes to the ask and a no from the call both lead
    to the same reminder (one node with two parents on different branches)."""
    return PlanGraph("solved", "a", {
        "a": PlanNode("a", "look r0", observe="seen r0", true="b", false="c"),
        "b": PlanNode("b", "ask r0", observe="agrees r0", true="s", false="goal"),
        "c": PlanNode("c", "call r0", observe="answers r0", true="goal", false="s"),
        "s": PlanNode("s", "remind r0", next="goal"),
    })


def test_a_shared_step_sits_below_both_parents_and_no_edges_cross() -> None:
    positions, edges = layout(shared_step())
    assert crossings(positions, edges) == 0
    assert positions["s"][1] < min(positions["b"][1], positions["c"][1])
    assert positions["b"][0] < positions["s"][0] < positions["c"][0] + 1e-9
    assert {(s, t, label) for s, t, label in edges if not t.startswith("goal")} == {
        ("a", "b", "yes"), ("a", "c", "no"), ("b", "s", "yes"), ("c", "s", "no")}
    assert len(set(positions.values())) == len(positions)  # no two boxes on one spot


def test_crossings_counts_a_crossing_pair() -> None:
    positions = {"a": (0.0, 0.0), "b": (1.0, -1.0), "c": (1.0, 0.0), "d": (0.0, -1.0)}
    assert crossings(positions, [("a", "b", ""), ("c", "d", "")]) == 1
    assert crossings(positions, [("a", "d", ""), ("c", "b", "")]) == 0


@pytest.fixture(scope="module")
def bottle():
    return customise("medication", {"find_bottle": "yes"})


def test_labels_are_short_plain_words_without_repeats(bottle) -> None:
    labels = Wording.load().labels(bottle.graph, bottle.domain)
    show = next(i for i, n in bottle.graph.nodes.items() if n.schema == "show_bottle")
    assert bottle.graph.nodes[show].action == "show_bottle bottle bottle"
    assert labels[show] == "Show the medication bottle"
    for label in labels.values():
        words = label.lower().split()
        assert "_" not in label and not label.startswith("The robot")
        assert all(a != b for a, b in pairwise(words)), label
    root = bottle.graph.root
    assert labels[root] == "Looks for the person and goes to them\nfinds the person?"


def test_the_picture_is_svg_that_fits_with_the_full_action_on_hover(bottle) -> None:
    picture = plan_picture(bottle.graph, bottle.domain, highlight=bottle.diff.added)
    svg = picture.svg
    head = svg[:svg.index(">")]
    assert "viewBox" in head and f"max-width:min(100%,{MAX_WIDTH}px)" in head
    width = float(re.search(r' width="([\d.]+)pt"', head).group(1))
    assert width <= 10 * 72  # drawn at most 10 inches wide: text at its size, unless shrunk
    titles = re.findall(r"<title>([^<]*)</title>", svg)
    assert "show_bottle bottle bottle" in titles and len(titles) == len(bottle.graph)
    assert "Show the medication bottle: show_bottle bottle bottle" in picture.caption
    assert "<details>" in picture._repr_html_()
    text = repr(picture)  # a console shows the steps, not the SVG's source
    assert text.startswith(f"a plan picture of {len(bottle.graph)} steps:\n")
    assert "<svg" not in text and "show_bottle bottle bottle" in text
    from carebook.ui.plan_diff import PlanPictures

    assert repr(PlanPictures((picture, picture))) == f"{text}\n\n{text}"


def test_to_dot_names_every_node_and_edge_with_labels_and_tooltips(bottle) -> None:
    graph = bottle.graph
    labels = Wording.load().labels(graph, bottle.domain)
    dot = graph.to_dot(labels)
    assert dot.startswith('digraph "plan" {') and dot.rstrip().endswith("}")
    for node in graph.walk():
        line = next(x for x in dot.splitlines() if x.strip().startswith(f'"{node.id}" ['))
        assert f'label="{labels[node.id]}"'.replace("\n", "\\n") in line
        assert f'tooltip="{node.action}' in line
    arrows = re.findall(r'^\s*"([^"]+)" -> "([^"]+)"', dot, re.M)
    assert sorted(arrows) == sorted((s, t) for s, t, _ in graph.edges())
    assert dot.count('[label="yes"]') == sum(n.is_sensing for n in graph.walk())


def test_to_networkx_is_the_same_graph(bottle) -> None:
    graph = bottle.graph
    exported = graph.to_networkx()
    assert set(exported.nodes) == {n.id for n in graph.walk()} | {"goal"}
    assert sorted((s, t, d["label"]) for s, t, d in exported.edges(data=True)) == sorted(
        graph.edges())
    assert exported.nodes[graph.root]["action"] == graph.nodes[graph.root].action
    import networkx as nx

    assert nx.is_directed_acyclic_graph(exported)
    assert all(nx.has_path(exported, graph.root, n) for n in exported.nodes)


def test_a_customisation_is_drawn_in_the_words_of_its_own_steps(bottle) -> None:
    from carebook.ui.plan_diff import customisation_picture

    before, after = customisation_picture(bottle).pictures
    assert "(a) medication: baseline" in before.svg and "(b) medication" in after.svg
    labels = [label for label, _ in after.steps]
    assert "Shows the person where the medication bottle is" in labels
    assert "Looks for the medication bottle finds the medication bottle?" in labels
    assert all("mediciness" not in label for label in labels)
