"""Prompt templates (package data `reasoners/prompts/*.txt`) and how they are filled."""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path

from exrap_drive.core.protocols import Demonstration, ResponseRequest, SkillRequest
from exrap_drive.core.types import Quad, Vocabulary

DIR = Path(__file__).parent / "prompts"


@lru_cache(maxsize=None)
def template(name: str) -> str:
    return (DIR / f"{name}.txt").read_text()


def memory_lines(quads: Sequence[Quad]) -> str:
    return "\n".join(f"({q.source}, {q.relation}, {q.target}, {q.t})" for q in sorted(quads, key=lambda q: q.t))


def query_prompt(req: ResponseRequest) -> str:
    return template("query").format(t=req.t, memory=memory_lines(req.retrieved) or "(nothing)",
                                    previous=req.previous, query=req.query.text)


def demo_lines(demos: Sequence[Demonstration]) -> str:
    out = []
    for d in demos:
        seen = ", ".join(" ".join(tr) for tr in sorted(d.observation)[:8])
        out.append(f"- tasks: {'; '.join(d.executions) or 'none'}; saw: {seen}; did: {d.skill}")
    return "\n".join(out) or "(none)"


def skill_prompt(req: SkillRequest) -> str:
    return template("skill").format(executions="; ".join(e.text for e in req.executions) or "(none due)",
                                    memory=memory_lines(req.retrieved) or "(nothing)",
                                    demonstrations=demo_lines(req.demonstrations))


def interpret_prompt(instruction: str, vocab: Vocabulary) -> str:
    states = sorted({v for g in vocab.exclusive_groups for v in g})
    places = ", ".join(f"{p}: {r}" for p, r in sorted(vocab.place_relation.items()))
    return template("interpret").format(entities=", ".join(vocab.entities), states=", ".join(states),
                                        places=places, instruction=instruction)
