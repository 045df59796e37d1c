"""The contingent PDDL parser: every construct of the seed's dialect (000, Figs. 2, 3, 9)."""

from __future__ import annotations

from pathlib import Path

import pytest

from carebook.pddl import (
    Action,
    And,
    Atom,
    Forall,
    Not,
    OneOf,
    Or,
    Pos,
    PredicateDecl,
    TypedName,
    Unknown,
    When,
    load_domain,
    load_problem,
    parse_domain,
    parse_problem,
)

DATA = Path(__file__).parent / "data" / "pddl"


def _domain(body: str, head: str = "") -> str:
    return f"(define (domain d) {head} {body})"


# -- the seed's figures ----------------------------------------------------------------


def test_fig2_fragment_parses_with_its_sensing_actions() -> None:
    domain = load_domain(DATA / "fig2_medication_fragment.pddl")
    assert domain.name == "shr_contingent"
    assert [a.name for a in domain.actions] == [
        "search_and_approach_person_success", "search_and_approach_person_fail",
        "notify", "check_sensor_on", "check_sensor_off",
    ]
    assert [a.name for a in domain.actions if a.is_sensing] == [
        "search_and_approach_person_success", "search_and_approach_person_fail",
        "check_sensor_on", "check_sensor_off",
    ]
    success = domain.action("search_and_approach_person_success")
    assert success == Action("search_and_approach_person_success",
                             observe=Atom("person_is_approached"))
    notify = domain.action("notify")
    assert notify.parameters == (TypedName("?msg", "message"),)
    assert notify.precondition == Atom("person_is_approached")
    assert notify.effect == And((
        Forall((TypedName("?ss", "sensor"),),
               When(Atom("sensor_after_notified", ("?ss", "?msg")),
                    Atom("available_to_check_s", ("?ss",)))),
        Atom("notified", ("?msg",)),
    ))
    assert domain.action("check_sensor_on").observe == Atom("is_on", ("?ss",))


def test_fig3_problem_parses_as_printed_against_the_fig2_domain() -> None:
    domain = load_domain(DATA / "fig2_medication_fragment.pddl")
    problem = load_problem(DATA / "fig3_problem.pddl", domain)
    assert problem.name == "task_conditional_medical"
    assert problem.domain_name == "shr_contingent"
    assert problem.objects[:4] == tuple(
        TypedName(n, "landmark") for n in ("door", "kitchen", "bedroom", "home"))
    assert problem.objects[4:] == (
        TypedName("medicine_robot_msg", "message"),
        TypedName("medicine_phone_msg", "phonemessage"),
        TypedName("mediciness", "sensor"),
    )
    on, off = Atom("is_on", ("mediciness",)), Atom("is_off", ("mediciness",))
    assert problem.init[6:] == (Unknown(on), Unknown(off), OneOf((on, off)),
                                Atom("is_not_safe"))
    assert problem.init[0] == Atom("robot_at", ("home",))
    assert problem.goal == Atom("is_safe")


def test_positions_point_at_the_source() -> None:
    path = DATA / "fig3_problem.pddl"
    problem = load_problem(path)
    lines = path.read_text().splitlines()
    oneof = problem.init[8]
    assert oneof.pos == Pos(str(path), oneof.pos.line, oneof.pos.column)
    assert lines[oneof.pos.line - 1][oneof.pos.column - 1:].startswith("(oneof")
    kitchen = problem.objects[1]
    assert lines[kitchen.pos.line - 1][kitchen.pos.column - 1:].startswith("kitchen")
    assert problem.pos == Pos(str(path), 4, 1)


def test_every_node_of_a_domain_has_a_position() -> None:
    domain = load_domain(DATA / "fig2_medication_fragment.pddl")
    notify = domain.action("notify")
    forall = notify.effect.parts[0]
    assert domain.pos.line == 4
    assert (notify.pos.line, notify.pos.column) == (37, 1)
    assert (forall.pos.line, forall.pos.column) == (41, 2)
    assert forall.body.pos.line == 41
    assert forall.body.condition.pos.line == 42
    assert forall.params[0].pos.line == 41
    assert all(p.pos is not None for p in domain.predicates)


# -- the dialect -----------------------------------------------------------------------


def test_all_domain_sections() -> None:
    domain = parse_domain("""
        (define (domain home)
          (:requirements :strips :typing :conditional-effects)
          (:types room hall - place place sensor)
          (:constants kitchen - room door_sensor - sensor hub)
          (:predicates (at ?p - place) (linked ?a ?b - place) (alarm))
          (:action go
            :parameters (?from ?to - place)
            :precondition (and (at ?from) (or (linked ?from ?to) (linked ?to ?from)))
            :effect (and (at ?to) (not (at ?from)))))
    """)
    assert domain.requirements == (":strips", ":typing", ":conditional-effects")
    assert domain.types == (("room", "place"), ("hall", "place"), ("place", "object"),
                            ("sensor", "object"))
    assert domain.constants == (TypedName("kitchen", "room"),
                                TypedName("door_sensor", "sensor"), TypedName("hub"))
    assert domain.predicates == (
        PredicateDecl("at", (TypedName("?p", "place"),)),
        PredicateDecl("linked", (TypedName("?a", "place"), TypedName("?b", "place"))),
        PredicateDecl("alarm"),
    )
    go = domain.action("go")
    assert go.precondition == And((Atom("at", ("?from",)), Or((
        Atom("linked", ("?from", "?to")), Atom("linked", ("?to", "?from"))))))
    assert go.effect == And((Atom("at", ("?to",)), Not(Atom("at", ("?from",)))))
    assert go.observe is None


def test_action_parts_are_optional_and_may_come_in_any_order() -> None:
    domain = parse_domain(_domain(
        "(:action idle) (:action look :observe (p) :precondition (q))"
        "(:action skip :precondition () :effect ())",
        "(:predicates (p) (q))"))
    assert domain.actions[0] == Action("idle")
    assert domain.actions[1] == Action("look", precondition=Atom("q"), observe=Atom("p"))
    assert domain.actions[2] == Action("skip")


def test_case_insensitive_everything_lower_cased() -> None:
    domain = parse_domain("""
        (DEFINE (DOMAIN Home) (:Requirements :STRIPS)
          (:TYPES Room) (:PREDICATES (At ?X - ROOM))
          (:ACTION Stay :PARAMETERS (?R - Room) :PRECONDITION (AT ?r)
                   :EFFECT (AND (at ?R)) :OBSERVE (At ?R)))""")
    assert domain.name == "home"
    assert domain.requirements == (":strips",)
    assert domain.types == (("room", "object"),)
    assert domain.predicates == (PredicateDecl("at", (TypedName("?x", "room"),)),)
    stay = domain.action("stay")
    assert stay.parameters == (TypedName("?r", "room"),)
    assert stay.precondition == Atom("at", ("?r",))
    assert stay.effect == And((Atom("at", ("?r",)),))


def test_commas_in_typed_lists_are_ignored() -> None:
    domain = parse_domain(_domain(
        "(:action a :parameters (?ob - object, ?asob - t, ?x, ?y) :effect (p ?ob ?asob))",
        "(:types t, u) (:predicates (p ?a - object, ?b - t))"))
    assert domain.types == (("t", "object"), ("u", "object"))
    assert domain.action("a").parameters == (
        TypedName("?ob"), TypedName("?asob", "t"), TypedName("?x"), TypedName("?y"))
    assert domain.predicates[0].params == (TypedName("?a"), TypedName("?b", "t"))


def test_untyped_names_are_objects_and_object_may_be_declared() -> None:
    domain = parse_domain(_domain("(:predicates (p ?x ?y - object ?z))",
                                  "(:types object t) (:constants c)"))
    assert domain.types == (("object", "object"), ("t", "object"))
    assert domain.constants == (TypedName("c", "object"),)
    assert all(p.type == "object" for p in domain.predicates[0].params)


def test_comments_and_whitespace() -> None:
    domain = parse_domain(";; head\n(define\t(domain d) ; name\n\n  (:predicates\r\n"
                          "  (p) ; one\n ) ; end\n) ; trailing\n")
    assert domain.predicates == (PredicateDecl("p"),)


@pytest.mark.parametrize("keyword", [": domain", ":domain", ":   domain", ":\tdomain"])
def test_blank_after_the_colon_is_accepted(keyword: str) -> None:
    problem = parse_problem(f"(define (problem p) ({keyword} d) (: objects a) (: init (q a))"
                            " (: goal (q a)))")
    assert problem.domain_name == "d"
    assert problem.objects == (TypedName("a"),)
    assert problem.init == (Atom("q", ("a",)),)
    assert problem.goal == Atom("q", ("a",))


def test_blank_after_the_colon_in_domain_sections() -> None:
    domain = parse_domain("(define (domain d) (: predicates (p)) (: action a : effect (p)))")
    assert domain.action("a").effect == Atom("p")


def test_init_with_unknown_oneof_and_or_in_source_order() -> None:
    problem = parse_problem("""
        (define (problem p) (:domain d) (:requirements :typing) (:objects s1 s2 - sensor)
          (:init (b) (unknown (on s1)) (oneof (on s1) (on s2) (and (on s1) (on s2)))
                 (or (on s1) (not (on s2))) (a)))""")
    assert problem.requirements == (":typing",)
    s1, s2 = Atom("on", ("s1",)), Atom("on", ("s2",))
    assert problem.init == (
        Atom("b"), Unknown(s1), OneOf((s1, s2, And((s1, s2)))), Or((s1, Not(s2))), Atom("a"))
    assert problem.goal is None


def test_goal_may_be_any_condition() -> None:
    problem = parse_problem("""(define (problem p) (:domain d) (:objects a b)
        (:goal (and (or (q a) (q b)) (not (q a)) (forall (?x) (q ?x)))))""")
    assert problem.goal == And((Or((Atom("q", ("a",)), Atom("q", ("b",)))),
                                Not(Atom("q", ("a",))),
                                Forall((TypedName("?x"),), Atom("q", ("?x",)))))


def test_forall_and_when_in_effects() -> None:
    domain = parse_domain(_domain(
        "(:action a :effect (forall (?s - sensor ?m) (when (and (p ?s) (q ?m)) "
        "(and (q ?m) (not (p ?s))))))",
        "(:types sensor) (:predicates (p ?s - sensor) (q ?m))"))
    assert domain.action("a").effect == Forall(
        (TypedName("?s", "sensor"), TypedName("?m")),
        When(And((Atom("p", ("?s",)), Atom("q", ("?m",)))),
             And((Atom("q", ("?m",)), Not(Atom("p", ("?s",)))))))


def test_names_may_look_like_keywords_where_no_keyword_can_stand() -> None:
    domain = parse_domain(_domain("(:action when :parameters (?and) :effect (or_not ?and))",
                                  "(:types either) (:constants domain problem - either) "
                                  "(:predicates (or_not ?x))"))
    assert domain.types == (("either", "object"),)
    assert domain.action("when").effect == Atom("or_not", ("?and",))
    assert [c.name for c in domain.constants] == ["domain", "problem"]


def test_hyphens_digits_and_underscores_in_names() -> None:
    domain = parse_domain(_domain("(:constants room-1 _hall2)(:predicates (at-room ?r-1))"))
    assert [c.name for c in domain.constants] == ["room-1", "_hall2"]
    assert domain.predicates[0] == PredicateDecl("at-room", (TypedName("?r-1"),))


def test_check_false_skips_the_semantic_checks() -> None:
    text = _domain("(:action a :effect (undeclared ?v))")
    assert parse_domain(text, check=False).action("a").effect == Atom("undeclared", ("?v",))


def test_load_accepts_str_paths_and_parse_accepts_utf8_bytes() -> None:
    path = DATA / "fig2_medication_fragment.pddl"
    assert load_domain(str(path)) == load_domain(path)
    assert parse_domain(path.read_bytes()) == load_domain(path)
