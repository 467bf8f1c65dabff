"""Who answers the "LLM" calls: the embedded reasoner (default) and language models."""

from __future__ import annotations

from collections.abc import Callable  # noqa: E402

from exrap_drive.errors import InputError  # noqa: E402


def parse_lm(spec: str) -> dict:
    """`embedded`, `hf:PATH_OR_HUB_ID`, `smollm2`, or `openai:MODEL@URL` (URL: http or https)."""
    if spec in ("", "embedded"):
        return {"kind": "embedded"}
    if spec == "smollm2":
        return {"kind": "smollm2"}
    if spec.startswith("hf:") and len(spec) > 3:
        return {"kind": "hf", "model": spec[3:]}
    if spec.startswith("openai:") and "@" in spec:
        model, url = spec[len("openai:"):].split("@", 1)
        if model and url:
            _check_url(url, spec)
            return {"kind": "openai", "model": model, "url": url}
    raise InputError(f"--lm {redact_lm(spec)!r}: accepted: embedded, smollm2, hf:PATH_OR_ID, openai:MODEL@URL")


def _check_url(url: str, spec: str) -> None:
    from urllib.parse import urlsplit

    shown = redact_lm(spec)
    try:
        parts = urlsplit(url)
        parts.port  # noqa: B018 (raises ValueError on a bad port)
    except ValueError as exc:
        raise InputError(f"--lm {shown!r}: the URL is malformed: {exc}") from None
    if parts.scheme not in ("http", "https") or not parts.hostname:
        raise InputError(f"--lm {shown!r}: the URL must be http://HOST[:PORT][/PATH] or https://...")


def redact_lm(spec: str) -> str:
    """The spec as it may be recorded or shown: no user, password, query or fragment in a URL."""
    if not spec.startswith("openai:") or "@" not in spec:
        return spec
    model, url = spec[len("openai:"):].split("@", 1)
    return f"openai:{model}@{redact_url(url)}"


def redact_url(url: str) -> str:
    from urllib.parse import urlsplit, urlunsplit

    try:
        p = urlsplit(url)
        host = p.hostname or ""
        if ":" in host:
            host = f"[{host}]"
        port = f":{p.port}" if p.port else ""
    except ValueError:
        return "<malformed URL>"
    return urlunsplit((p.scheme, host + port, p.path, "", ""))


def check_lm(spec: str) -> None:
    """Refuse a reasoner that cannot run, without loading a model: a malformed spec, an
    OpenAI-compatible server that does not answer or lacks logprobs, a missing model folder."""
    from pathlib import Path

    s = parse_lm(spec)
    if s["kind"] == "openai":
        from exrap_drive.reasoners.openai import OpenAIBackend

        OpenAIBackend(s["model"], s["url"])  # probes the server
    elif s["kind"] == "smollm2":
        from exrap_drive.reasoners.hf import smollm2_folder

        smollm2_folder()
    elif s["kind"] == "hf":
        m = s["model"]
        local = Path(m).expanduser()
        if (m.startswith((".", "/", "~")) or local.exists()) and not (local / "config.json").is_file():
            raise InputError(f"--lm {spec!r}: {local} is not a model folder (no config.json)")


def reasoner_factory(spec: str, vocab, encoder, cache_path=None, use_cache: bool = True,
                     interpreter: str | None = None, max_new_tokens: int = 40) -> tuple[Callable, str]:
    """A factory of fresh reasoners (one per episode) that share one loaded model.

    Generation is greedy (deterministic, so episodes repeat bit for bit); the paper's
    temperature 0.33 (table 10) would make the interpreter's JSON vary between runs.
    """
    from exrap_drive.reasoners.embedded import EmbeddedReasoner

    s = parse_lm(spec)
    if s["kind"] == "embedded":
        return (lambda: EmbeddedReasoner(vocab, encoder)), "embedded"
    from exrap_drive.reasoners.cache import CallCache, NoCache
    from exrap_drive.reasoners.lm import LMReasoner

    cache = CallCache(cache_path) if use_cache else NoCache()
    if s["kind"] == "openai":
        from exrap_drive.reasoners.openai import OpenAIBackend

        backend = OpenAIBackend(s["model"], s["url"])
    else:
        from exrap_drive.reasoners.hf import HFBackend, smollm2_folder

        if s["kind"] == "smollm2":
            backend = HFBackend(smollm2_folder())
            backend.model = "SmolLM2-135M-Instruct"
        else:
            backend = HFBackend(s["model"])
    interpreter = interpreter or interpreter_default(s)
    name = f"{backend.backend}:{backend.model}"
    return (lambda: LMReasoner(backend, vocab, cache, encoder, interpreter, max_new_tokens)), name


def interpreter_default(s: dict) -> str:
    """The model reads the instructions; where its answer has no JSON or does not ground, the
    embedded interpreter stands in (with a one-line notice). `--lm-interpreter lm` is strict."""
    return "lm+embedded"
