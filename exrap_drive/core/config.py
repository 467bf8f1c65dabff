"""ExRAP hyperparameters: one place, each default naming where it comes from."""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Any

from exrap_drive.errors import InputError


@dataclass(frozen=True)
class ExrapConfig:
    """Hyperparameters of the ExRAP agent.

    Paper defaults are from table 10 ("Hyperparameter settings for ExRAP"); the rest are this
    project's choices where the paper is silent, documented next to each field.
    """

    k: int = 12  # table 10: quadruples retrieved by Phi_R
    samples: int = 10  # table 10: iterations of the query evaluator (retrievals for R, eq. 7)
    theta: float = 0.5  # table 10: filtering threshold of eq. 8
    w_r: float = 1.0  # table 10: exploration weight of eq. 12
    # table 10 gives w_T = 0.01 for Llama-3 log-likelihoods. The embedded reasoner's v_T is in
    # skill steps of goal progress (about one per skill), a scale ~100x smaller than summed
    # logits, so it documents its own weight: see EmbeddedReasoner.W_T.
    w_t: float | None = None
    demonstrations: int = 3  # table 10: number of prompts (demonstrations retrieved)
    temperature: float = 0.33  # table 10: LLM temperature (used by the language-model reasoners)
    max_new_tokens: int = 40  # table 10
    # Not in the paper: softmax temperature of the retriever over cosine similarities.
    retrieval_temperature: float = 0.05
    # Not in the paper: the smallest entropy increase [bits] the fallback projection enforces
    # when no sample meets the temporal-consistency constraint (eq. 6).
    entropy_margin: float = 1e-3
    # Not in the paper: clip each query's eq. 11 term at 0 (see planner.exploration_term).
    # Where the agent can stand still (the household), the unclipped ratio traps it in a room
    # between two queries' regions for good; on roads every skill moves the ego and the
    # unclipped form explores better, so scenarios/drive.toml turns the clip off. Measured
    # figures for both worlds are in the README.
    explore_clip: bool = True
    # Not in the paper: the form of v_R. "reach" (default): eq. 10-11 over observability-anchored
    # distances, discounted, with a short lookahead (planner.reach_exploration); "eq11": the
    # paper's literal one-step form over TEKG hop counts (the exrap-eq11 variant).
    explore_form: str = "reach"
    # Not in the paper: the discount per skill of the "reach" form (information sooner is worth
    # more; 0.6 halves a query's worth in about 1.4 skills) and its lookahead depth in skills.
    explore_gamma: float = 0.6
    explore_depth: int = 3
    temporal_consistency: bool = True  # off in the exrap-tc ablation
    exploration: bool = True  # off in the exrap-exp ablation
    memory: bool = True  # off in the exrap-ma ablation

    def __post_init__(self) -> None:
        if self.k < 1:
            raise InputError(f"agent config: k must be >= 1, got {self.k}")
        if self.samples < 1:
            raise InputError(f"agent config: samples must be >= 1, got {self.samples}")
        if not 0.0 <= self.theta < 1.0:
            raise InputError(f"agent config: theta must be in [0, 1), got {self.theta}")
        if self.retrieval_temperature <= 0:
            raise InputError("agent config: retrieval_temperature must be > 0")
        if self.explore_form not in ("reach", "eq11"):
            raise InputError(f"agent config: explore_form must be 'reach' or 'eq11', got {self.explore_form!r}")
        if not 0.0 < self.explore_gamma < 1.0:
            raise InputError(f"agent config: explore_gamma must be in (0, 1), got {self.explore_gamma}")
        if not 1 <= self.explore_depth <= 6:
            raise InputError(f"agent config: explore_depth must be in 1..6, got {self.explore_depth}")

    @classmethod
    def from_mapping(cls, data: dict[str, Any], where: str = "[agent]") -> ExrapConfig:
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise InputError(f"{where}: unknown key(s) {unknown}; accepted: {sorted(known)}")
        return replace(cls(), **data)
