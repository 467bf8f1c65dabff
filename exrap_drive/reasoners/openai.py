"""An OpenAI-compatible completions server (vLLM, llama.cpp server, Ollama) by base URL."""

from __future__ import annotations

import json
import time
import urllib.error
import urllib.request
from collections.abc import Sequence

from exrap_drive.errors import InputError
from exrap_drive.reasoners.lm import normalise


class ServerError(RuntimeError):
    pass


class OpenAIBackend:
    """Uses /v1/completions with logprobs: top logprobs of the first token for P(Yes), and
    `echo` with prompt logprobs to score skills. A probe at start refuses a server that lacks
    either. Requests time out and are retried with exponential backoff."""

    backend = "openai"

    def __init__(self, model: str, url: str, timeout_s: float = 30.0, retries: int = 3,
                 backoff_s: float = 0.5, api_key: str | None = None):
        self.model = model
        base = url.rstrip("/")
        self.endpoint = base + ("/completions" if base.endswith("/v1") else "/v1/completions")
        self.timeout_s, self.retries, self.backoff_s = timeout_s, retries, backoff_s
        self.api_key = api_key
        self.probe()

    def _post(self, payload: dict) -> dict:
        data = json.dumps({"model": self.model, **payload}).encode()
        headers = {"Content-Type": "application/json"}
        if self.api_key:
            headers["Authorization"] = f"Bearer {self.api_key}"
        last: Exception | None = None
        for attempt in range(self.retries + 1):
            try:
                req = urllib.request.Request(self.endpoint, data=data, headers=headers, method="POST")
                with urllib.request.urlopen(req, timeout=self.timeout_s) as resp:
                    return json.loads(resp.read())
            except urllib.error.HTTPError as exc:
                if exc.code not in (429, 500, 502, 503, 504):
                    raise ServerError(f"{self.endpoint}: HTTP {exc.code}: {exc.read()[:200]!r}") from exc
                last = exc
            except (urllib.error.URLError, TimeoutError, ConnectionError) as exc:
                last = exc
            if attempt < self.retries:
                time.sleep(self.backoff_s * 2**attempt)
        raise ServerError(f"{self.endpoint}: no answer after {self.retries + 1} tries: {last}")

    def probe(self) -> None:
        """Refuse clearly when the server lacks what the calls need."""
        try:
            r = self._post({"prompt": "Answer: Yes", "max_tokens": 1, "logprobs": 5, "echo": True,
                            "temperature": 0})
        except ServerError as exc:
            raise InputError(f"openai server {self.endpoint} unreachable or failing: {exc}") from exc
        try:
            lp = r["choices"][0]["logprobs"]
            ok = lp["top_logprobs"] and lp["token_logprobs"] and "text_offset" in lp
        except (KeyError, IndexError, TypeError):
            ok = False
        if not ok:
            raise InputError(f"openai server {self.endpoint} (model {self.model}) does not return logprobs with"
                             " echo on /v1/completions, which P(Yes) and skill scoring need")

    def p_yes(self, prompts: Sequence[str]) -> list[tuple[float, int]]:
        r = self._post({"prompt": list(prompts), "max_tokens": 1, "logprobs": 20, "temperature": 0})
        choices = sorted(r["choices"], key=lambda c: c.get("index", 0))
        n_tok = int(r.get("usage", {}).get("prompt_tokens", 0)) // max(len(prompts), 1)
        out = []
        for c in choices:
            top = (c["logprobs"]["top_logprobs"] or [{}])[0]
            yes = max((v for k, v in top.items() if k.strip().lower() == "yes"), default=None)
            no = max((v for k, v in top.items() if k.strip().lower() == "no"), default=None)
            if yes is None and no is None:
                p = 0.5
            else:
                p = normalise(yes if yes is not None else no - 20.0, no if no is not None else yes - 20.0)
            out.append((p, n_tok))
        return out

    def loglik(self, prefix: str, continuations: Sequence[str]) -> list[tuple[float, int]]:
        texts = [prefix + " " + c for c in continuations]
        r = self._post({"prompt": texts, "max_tokens": 0, "logprobs": 0, "echo": True, "temperature": 0})
        out = []
        for c in sorted(r["choices"], key=lambda c: c.get("index", 0)):
            lp = c["logprobs"]
            total = sum(v for v, off in zip(lp["token_logprobs"], lp["text_offset"])
                        if v is not None and off >= len(prefix))
            out.append((float(total), len(lp["token_logprobs"])))
        return out

    def generate(self, prompt: str, max_new_tokens: int) -> tuple[str, int]:
        r = self._post({"prompt": prompt, "max_tokens": max_new_tokens, "temperature": 0})
        return r["choices"][0]["text"], int(r.get("usage", {}).get("prompt_tokens", 0))
