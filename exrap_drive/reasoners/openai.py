"""An OpenAI-compatible completions server (vLLM, llama.cpp server, Ollama) by base URL."""

from __future__ import annotations

import contextlib
import json
import math
import os
import time
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Sequence

from exrap_drive.errors import InputError, ServiceError
from exrap_drive.reasoners.lm import normalise


def _origin(url: str) -> tuple[str, str, int | None]:
    p = urllib.parse.urlsplit(url)
    port = p.port or {"http": 80, "https": 443}.get(p.scheme)
    return p.scheme.lower(), (p.hostname or "").lower(), port


class _SameOriginRedirects(urllib.request.HTTPRedirectHandler):
    """urllib's redirect handler copies every header, the bearer token included, to wherever a
    redirect points: here credentials follow a redirect only within the same scheme, host and
    port."""

    def redirect_request(self, req, fp, code, msg, headers, newurl):
        new = super().redirect_request(req, fp, code, msg, headers, newurl)
        if new is not None and _origin(newurl) != _origin(req.full_url):
            for name in list(new.headers):
                if name.lower() in ("authorization", "cookie", "proxy-authorization"):
                    new.remove_header(name)
        return new


_OPENER = urllib.request.build_opener(_SameOriginRedirects)


class ServerError(ServiceError):
    pass


class OpenAIBackend:
    """Uses /v1/completions with logprobs: top logprobs of the first token for P(Yes), and
    `echo` with prompt logprobs to score skills. A probe at start refuses a server that lacks
    either. Retries with exponential backoff; a call (all its tries) never takes longer than
    `timeout_s` (default 30 s, or EXRAP_DRIVE_LM_TIMEOUT_S).

    Credentials: OPENAI_API_KEY, when set, is sent as a bearer token; a user:password in the
    URL is sent the same way. Neither, nor the URL's query string, is ever recorded: what
    results, summaries and messages show is `redact_url(url)`.
    """

    backend = "openai"

    def __init__(self, model: str, url: str, timeout_s: float | None = None, retries: int = 3,
                 backoff_s: float = 0.5, api_key: str | None = None):
        from urllib.parse import unquote, urlsplit, urlunsplit

        from exrap_drive.reasoners import redact_url

        self.model = model
        p = urlsplit(url)
        netloc = (p.hostname or "") if ":" not in (p.hostname or "") else f"[{p.hostname}]"
        netloc += f":{p.port}" if p.port else ""
        base = urlunsplit((p.scheme, netloc, p.path, "", "")).rstrip("/")
        path = base + ("/completions" if base.endswith("/v1") else "/v1/completions")
        self.endpoint = path + (f"?{p.query}" if p.query else "")
        self.shown = redact_url(path)  # what messages say
        if timeout_s is None:
            given = os.environ.get("EXRAP_DRIVE_LM_TIMEOUT_S", "30")
            try:
                timeout_s = float(given)
            except ValueError:
                timeout_s = math.nan
            if not (math.isfinite(timeout_s) and 0 < timeout_s <= 86_400):
                raise InputError(f"EXRAP_DRIVE_LM_TIMEOUT_S must be a number of seconds in (0, 86400], got {given!r}")
        self.timeout_s, self.retries, self.backoff_s = max(timeout_s, 0.1), retries, backoff_s
        self.api_key = api_key or os.environ.get("OPENAI_API_KEY") or (
            unquote(p.password or p.username or "") or None)
        self.probe()

    def _post(self, payload: dict) -> dict:
        data = json.dumps({"model": self.model, **payload}).encode()
        headers = {"Content-Type": "application/json"}
        if self.api_key:
            headers["Authorization"] = f"Bearer {self.api_key}"
        last: Exception | str | None = None
        deadline = time.monotonic() + self.timeout_s
        tries = 0
        for attempt in range(self.retries + 1):
            left = deadline - time.monotonic()
            if left <= 0:
                break
            tries += 1
            try:
                req = urllib.request.Request(self.endpoint, data=data, headers=headers, method="POST")
                with _OPENER.open(req, timeout=left) as resp:
                    body = resp.read()
            except urllib.error.HTTPError as exc:
                if exc.code not in (429, 500, 502, 503, 504):
                    raise ServerError(f"{self.shown}: HTTP {exc.code}: {exc.read()[:200]!r}") from None
                last = f"HTTP {exc.code}"
            except (urllib.error.URLError, TimeoutError, ConnectionError, OSError) as exc:
                last = getattr(exc, "reason", None) or exc
            else:
                try:
                    answer = json.loads(body)
                except ValueError:
                    raise ServerError(f"{self.shown}: the server answered something that is not JSON:"
                                      f" {body[:80]!r}") from None
                if not isinstance(answer, dict):
                    raise ServerError(f"{self.shown}: the server answered JSON that is not an object:"
                                      f" {body[:80]!r}")
                return answer
            if attempt < self.retries:
                time.sleep(max(0.0, min(self.backoff_s * 2**attempt, deadline - time.monotonic())))
        raise ServerError(f"{self.shown}: no answer after {tries} tries (a call is given {self.timeout_s:g} s"
                          f" in all): {last}")

    def probe(self) -> None:
        """Refuse clearly when the server lacks what the calls need."""
        try:
            r = self._post({"prompt": "Answer: Yes", "max_tokens": 1, "logprobs": 5, "echo": True,
                            "temperature": 0})
        except ServerError as exc:
            raise InputError(f"openai server {self.shown} unreachable or failing: {exc}") from None
        try:
            lp = r["choices"][0]["logprobs"]
            ok = lp["top_logprobs"] and lp["token_logprobs"] and "text_offset" in lp
        except (KeyError, IndexError, TypeError):
            ok = False
        if not ok:
            raise InputError(f"openai server {self.shown} (model {self.model}) does not return logprobs with"
                             " echo on /v1/completions, which P(Yes) and skill scoring need")

    def p_yes(self, prompts: Sequence[str]) -> list[tuple[float, int]]:
        with self._shape("P(Yes)"):
            return self._p_yes(prompts)

    def loglik(self, prefix: str, continuations: Sequence[str]) -> list[tuple[float, int]]:
        with self._shape("skill scores"):
            return self._loglik(prefix, continuations)

    def generate(self, prompt: str, max_new_tokens: int) -> tuple[str, int]:
        with self._shape("generation"):
            return self._generate(prompt, max_new_tokens)

    @contextlib.contextmanager
    def _shape(self, what: str):
        try:
            yield
        except (KeyError, IndexError, TypeError, ValueError, AttributeError) as exc:
            raise ServerError(f"{self.shown}: the answer for {what} is not what an OpenAI completions"
                              f" server sends ({type(exc).__name__}: {exc})") from None

    def _p_yes(self, prompts: Sequence[str]) -> list[tuple[float, int]]:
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

    def _loglik(self, prefix: str, continuations: Sequence[str]) -> list[tuple[float, int]]:
        texts = [prefix + " " + c for c in continuations]
        r = self._post({"prompt": texts, "max_tokens": 0, "logprobs": 0, "echo": True, "temperature": 0})
        out = []
        for c in sorted(r["choices"], key=lambda c: c.get("index", 0)):
            lp = c["logprobs"]
            total = sum(v for v, off in zip(lp["token_logprobs"], lp["text_offset"])
                        if v is not None and off >= len(prefix))
            out.append((float(total), len(lp["token_logprobs"])))
        return out

    def _generate(self, prompt: str, max_new_tokens: int) -> tuple[str, int]:
        r = self._post({"prompt": prompt, "max_tokens": max_new_tokens, "temperature": 0})
        return r["choices"][0]["text"], int(r.get("usage", {}).get("prompt_tokens", 0))
