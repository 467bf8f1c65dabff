"""The language-model reasoners, offline: a tiny llama built here, and a local HTTP server."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
from http.server import BaseHTTPRequestHandler, HTTPServer
from pathlib import Path

import pytest

from exrap_drive.core.protocols import ResponseRequest
from exrap_drive.core.types import Fact, Quad, Query
from exrap_drive.errors import GroundingError, InputError
from exrap_drive.reasoners.cache import CallCache
from exrap_drive.reasoners.lm import LMReasoner, normalise

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def tiny_lm(tmp_path_factory):
    """A random llama (hidden 64, 2 layers) and a BPE tokenizer trained on a few strings."""
    torch = pytest.importorskip("torch")
    from tokenizers import Tokenizer, models, pre_tokenizers, trainers
    from transformers import LlamaConfig, LlamaForCausalLM, PreTrainedTokenizerFast

    folder = tmp_path_factory.mktemp("tiny")
    tok = Tokenizer(models.BPE(unk_token="<unk>"))
    tok.pre_tokenizer = pre_tokenizers.ByteLevel(add_prefix_space=False)
    corpus = ["Answer: Yes", "Answer: No", "the tv is off", "walk kitchen grab apple put desk",
              "Memory: (tv, is, on, 3) Condition: radio is off Does the condition hold now?"] * 20
    tok.train_from_iterator(corpus, trainers.BpeTrainer(vocab_size=300, special_tokens=["<unk>", "<pad>", "</s>"],
                                                        initial_alphabet=pre_tokenizers.ByteLevel.alphabet()))
    fast = PreTrainedTokenizerFast(tokenizer_object=tok, unk_token="<unk>", pad_token="<pad>", eos_token="</s>")
    fast.save_pretrained(folder)
    torch.manual_seed(0)
    cfg = LlamaConfig(vocab_size=len(fast), hidden_size=64, intermediate_size=128, num_hidden_layers=2,
                      num_attention_heads=4, num_key_value_heads=4, max_position_embeddings=1024,
                      pad_token_id=fast.pad_token_id, eos_token_id=fast.eos_token_id)
    LlamaForCausalLM(cfg).save_pretrained(folder)
    return folder


def test_normalised_yes_no_sum_to_one():
    p = normalise(2.0, -1.0)
    assert p == pytest.approx(1 / (1 + 2.718281828 ** -3))
    assert p + normalise(-1.0, 2.0) == pytest.approx(1.0)


def test_hf_batch_equals_one_at_a_time(tiny_lm):
    from exrap_drive.reasoners.hf import HFBackend

    b = HFBackend(tiny_lm)
    prompts = ["Answer:", "the tv is off. Answer:", "Memory: (tv, is, on, 3) Condition: radio is off Answer:"]
    batch = b.p_yes(prompts)
    one = [b.p_yes([p])[0] for p in prompts]
    assert all(0.0 < p < 1.0 for p, _ in batch)
    assert [p for p, _ in batch] == pytest.approx([p for p, _ in one], abs=1e-5)
    lb = b.loglik("walk kitchen", ["grab apple", "put desk", "grab"])
    lo = [b.loglik("walk kitchen", [c])[0] for c in ("grab apple", "put desk", "grab")]
    assert [v for v, _ in lb] == pytest.approx([v for v, _ in lo], abs=1e-4)
    assert all(v < 0 for v, _ in lb)


def test_cache_serves_repeated_calls(tiny_lm, tmp_path, vocab):
    from exrap_drive.reasoners.hf import HFBackend

    r = LMReasoner(HFBackend(tiny_lm), vocab, CallCache(tmp_path / "c.sqlite"), interpreter="grammar")
    req = ResponseRequest(Query(0, Fact("tv", "is", "off"), "tv is off"), 5, (Quad("tv", "is", "on", 3),), 0.5)
    first = r.respond([req, req])
    assert r.stats["calls"] == 1 and r.stats["cache_hits"] == 1  # the batch itself shares the key
    again = LMReasoner(HFBackend(tiny_lm), vocab, CallCache(tmp_path / "c.sqlite"), interpreter="grammar")
    assert again.respond([req]) == first[:1] and again.stats["calls"] == 0


def test_lm_interpreter_refuses_ungrounded_json(tiny_lm, tmp_path, vocab):
    from exrap_drive.reasoners.hf import HFBackend

    r = LMReasoner(HFBackend(tiny_lm), vocab, CallCache(tmp_path / "c.sqlite"), interpreter="lm", max_new_tokens=8)
    with pytest.raises(GroundingError, match="If the radio is off, turn it on."):
        r.interpret(["If the radio is off, turn it on."])
    fallback = LMReasoner(HFBackend(tiny_lm), vocab, CallCache(tmp_path / "c.sqlite"), interpreter="lm+grammar",
                          max_new_tokens=8)
    assert fallback.interpret(["If the radio is off, turn it on."]).queries[0].fact == Fact("radio", "is", "off")


class _Answers:
    """A backend that answers every interpretation prompt with the same text."""

    backend, model = "fake", "fake"

    def __init__(self, text):
        self.text = text

    def generate(self, prompt, max_new_tokens):
        return self.text, 1


def test_lm_interpreter_falls_back_with_one_notice(tiny_lm, tmp_path, vocab, capsys):
    from exrap_drive.reasoners.hf import HFBackend

    r = LMReasoner(HFBackend(tiny_lm), vocab, CallCache(tmp_path / "c.sqlite"), max_new_tokens=8)
    assert r.interpreter == "lm+embedded"  # the default
    for _ in range(2):  # a second episode reads the instruction again; the notice is not repeated
        q = r.interpret(["Switch the radio on whenever it is off."])
        assert q.queries[0].fact == Fact("radio", "is", "off") and q.executions[0].goal == (Fact("radio", "is", "on"),)
    notices = [line for line in capsys.readouterr().err.splitlines() if "notice" in line]
    assert len(notices) == 1 and "radio is off -> radio is on" in notices[0]


def test_lm_json_that_asks_the_impossible_falls_back(tmp_path):
    from tests.core.instruction_set import world

    drive = world("drive")
    moves_building = ('{"condition": {"subject": "blue", "relation": "is", "value": "calling"}, '
                      '"goal": {"subject": "blue", "relation": "at", "value": "yellow"}}')
    r = LMReasoner(_Answers(moves_building), drive, CallCache(tmp_path / "c.sqlite"))
    q = r.interpret(["Whenever the blue building is calling, pick up its goods and drop them at the yellow building."])
    assert q.executions[0].goal == (Fact("goods_blue", "at", "yellow"),)
    strict = LMReasoner(_Answers(moves_building), drive, CallCache(tmp_path / "c2.sqlite"), interpreter="lm")
    with pytest.raises(GroundingError, match="no skill puts blue at yellow"):
        strict.interpret(["Whenever the blue building is calling, take its goods to yellow."])
    good = ('{"condition": {"subject": "blue", "relation": "is", "value": "calling"}, '
            '"goal": {"subject": "goods_blue", "relation": "at", "value": "white"}}')
    q = LMReasoner(_Answers(good), drive, CallCache(tmp_path / "c3.sqlite")).interpret(["anything"])
    assert q.executions[0].goal == (Fact("goods_blue", "at", "white"),)  # a grounded reading is the model's


@pytest.mark.slow
def test_run_with_a_tiny_model_and_paraphrased_instructions_completes(tiny_lm, tmp_path):
    """The model writes no usable JSON; the embedded interpreter stands in, and the run goes on."""
    sc = tmp_path / "scenarios" / "mine.toml"
    sc.parent.mkdir()
    sc.write_text('env = "home"\nprofile = "virtualhome"\nscale = 3\nsteps = 4\nseeds = 1\nretriever = "lexical"\n'
                  'instructions = ["Switch the radio on whenever it is off.", "Don\'t ever turn the TV on.",\n'
                  '  "Make sure the cupboard is shut if someone leaves it open.", "Towels belong in the closet."]\n')
    env = {**__import__("os").environ, "XDG_CACHE_HOME": str(tmp_path / "cache")}
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(sc), "--seed", "0",
                        "--lm", f"hf:{tiny_lm}", "--out", str(tmp_path / "o")],
                       capture_output=True, text=True, cwd=ROOT, timeout=600, env=env)
    assert r.returncode == 0, r.stderr
    assert r.stderr.count("using the embedded interpreter's") == 4
    assert "radio is off -> radio is on" in r.stdout and "towel not inside closet -> towel inside closet" in r.stdout
    assert json.loads((tmp_path / "o" / "summary.json").read_text())["episodes"][0]["steps"] == 4
    # (--lm-interpreter lm keeps the strict behaviour: test_lm_interpreter_refuses_ungrounded_json)


def test_run_with_a_local_hf_model_completes(tiny_lm, lexical_scenario, tmp_path):
    out = tmp_path / "o"
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(lexical_scenario), "--seed", "0",
                        "--steps", "4", "--lm", f"hf:{tiny_lm}", "--lm-interpreter", "grammar", "--out", str(out)],
                       capture_output=True, text=True, cwd=ROOT, timeout=600,
                       env={**__import__("os").environ, "XDG_CACHE_HOME": str(tmp_path / "cache")})
    assert r.returncode == 0, r.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["reasoner"].startswith("hf:") and s["episodes"][0]["reasoner_stats"]["calls"] > 0


# -- the openai path against a local server ------------------------------------------------------
class _Handler(BaseHTTPRequestHandler):
    mode = "ok"
    fails_left = 0
    seen: list = []  # (path, Authorization header) of every request

    def log_message(self, *a):
        pass

    def do_POST(self):
        body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        cls = type(self)
        cls.seen.append((self.path, self.headers.get("Authorization")))
        if cls.mode == "not-json":
            self.send_response(200)
            self.end_headers()
            self.wfile.write(b"<html>a proxy's error page</html>")
            return
        if cls.fails_left > 0:
            cls.fails_left -= 1
            self.send_response(503)
            self.end_headers()
            return
        prompts = body["prompt"] if isinstance(body["prompt"], list) else [body["prompt"]]
        choices = []
        for i, p in enumerate(prompts):
            if cls.mode == "no-logprobs":
                choices.append({"index": i, "text": " Yes", "logprobs": None})
                continue
            if body.get("echo"):
                words = p.split(" ")
                offs, pos = [], 0
                for w in words:
                    offs.append(pos)
                    pos += len(w) + 1
                lp = {"tokens": words, "token_logprobs": [None] + [-1.0] * (len(words) - 1),
                      "text_offset": offs, "top_logprobs": [{" Yes": -0.2}]}
                choices.append({"index": i, "text": "", "logprobs": lp})
            elif body.get("max_tokens", 0) == 1:
                choices.append({"index": i, "text": " Yes", "logprobs": {
                    "tokens": [" Yes"], "token_logprobs": [-0.3], "text_offset": [len(p)],
                    "top_logprobs": [{" Yes": -0.3, " No": -1.5, " Maybe": -4.0}]}})
            else:
                choices.append({"index": i, "text": '{"condition": {"subject": "radio", "relation": "is", "value": '
                                '"off", "negated": false}, "goal": {"subject": "radio", "relation": "is", '
                                '"value": "on", "negated": false}}'})
        data = json.dumps({"choices": choices, "usage": {"prompt_tokens": 10 * len(prompts)}}).encode()
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)


@pytest.fixture
def server():
    srv = HTTPServer(("127.0.0.1", 0), _Handler)
    th = threading.Thread(target=srv.serve_forever, daemon=True)
    th.start()
    _Handler.mode, _Handler.fails_left, _Handler.seen = "ok", 0, []
    yield f"http://127.0.0.1:{srv.server_address[1]}"
    srv.shutdown()


def test_openai_backend_p_yes_skills_and_json(server, vocab, tmp_path):
    from exrap_drive.reasoners.openai import OpenAIBackend

    b = OpenAIBackend("tiny", server, backoff_s=0.01)
    (p, _), = b.p_yes(["Answer:"])
    assert p == pytest.approx(normalise(-0.3, -1.5))
    scores = b.loglik("walk to", ["the kitchen now", "x"])
    assert [s for s, _ in scores] == [-3.0, -1.0]
    r = LMReasoner(b, vocab, CallCache(tmp_path / "c.sqlite"))
    q = r.interpret(["If the radio is off, turn it on."])
    assert q.queries[0].fact == Fact("radio", "is", "off") and q.executions[0].goal[0] == Fact("radio", "is", "on")


def test_openai_refuses_a_server_without_logprobs(server):
    from exrap_drive.reasoners.openai import OpenAIBackend

    _Handler.mode = "no-logprobs"
    with pytest.raises(InputError, match="logprobs"):
        OpenAIBackend("tiny", server, backoff_s=0.01)


def test_openai_retries_with_backoff(server):
    from exrap_drive.reasoners.openai import OpenAIBackend

    _Handler.fails_left = 2
    b = OpenAIBackend("tiny", server, retries=3, backoff_s=0.01)  # the probe survives two 503s
    assert b.p_yes(["x"])[0][0] > 0.5
    _Handler.fails_left = 10
    with pytest.raises(InputError, match="no answer after 2 tries"):
        OpenAIBackend("tiny", server, retries=1, backoff_s=0.01)


def test_credentials_are_sent_but_never_recorded(server, tmp_path):
    """Item 11: a key in the URL's query, a user:password, and OPENAI_API_KEY reach the server
    and never results.csv, summary.json, table.md, the logs or the messages."""
    sc = tmp_path / "s.toml"
    sc.write_text('env = "home"\ninstructions = ["If the radio is off, turn it on."]\nscale = 1\nsteps = 2\n'
                  'seeds = 1\nretriever = "lexical"\n')
    host = server.split("://", 1)[1]
    spec = f"openai:tiny@http://user:PASSWORD@{host}/?api_key=SECRET"
    out = tmp_path / "c"
    env = {**__import__("os").environ, "XDG_CACHE_HOME": str(tmp_path / "cache"), "OPENAI_API_KEY": "ENVKEY"}
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "compare", str(sc), "--agents", "exrap",
                        "--schedules", "medium", "--seeds", "1", "--lm", f"embedded,{spec}", "--out", str(out),
                        "--quiet"], capture_output=True, text=True, cwd=ROOT, timeout=600, env=env)
    assert r.returncode == 0, r.stderr
    written = [p for p in out.rglob("*") if p.is_file()]
    assert any(p.suffix == ".mcap" for p in written)
    for p in written:
        data = p.read_bytes()
        for secret in (b"SECRET", b"PASSWORD", b"ENVKEY", b"api_key"):
            assert secret not in data, (p, secret)
    for secret in ("SECRET", "PASSWORD", "ENVKEY"):
        assert secret not in r.stdout + r.stderr
    assert "exrap@openai:tiny@http://" in (out / "results.csv").read_text()
    assert ("/v1/completions?api_key=SECRET", "Bearer ENVKEY") in _Handler.seen  # sent, as asked


def test_a_server_that_never_answers_times_out_by_the_documented_timeout(lexical_scenario, tmp_path):
    """Item 13: the probe gives up after EXRAP_DRIVE_LM_TIMEOUT_S in all, retries included."""
    import os
    import socket
    import time

    silent = socket.socket()
    silent.bind(("127.0.0.1", 0))
    silent.listen(8)  # accepts, never answers
    try:
        t0 = time.time()
        r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(lexical_scenario), "--lm",
                            f"openai:m@http://127.0.0.1:{silent.getsockname()[1]}", "--out", str(tmp_path / "o")],
                           capture_output=True, text=True, cwd=ROOT, timeout=120,
                           env={**os.environ, "EXRAP_DRIVE_LM_TIMEOUT_S": "2"})
        took = time.time() - t0
    finally:
        silent.close()
    assert r.returncode == 2 and "no answer" in r.stderr, r.stderr
    assert took < 15 and not (tmp_path / "o").exists()


def test_a_server_answering_something_else_than_json_is_a_clear_error(server):
    from exrap_drive.reasoners.openai import OpenAIBackend

    _Handler.mode = "not-json"
    with pytest.raises(InputError, match="not JSON"):
        OpenAIBackend("tiny", server, backoff_s=0.01)


def test_a_corrupt_cache_file_or_row_is_set_aside_with_a_notice(tmp_path, capsys):
    """Item 15."""
    path = tmp_path / "c.sqlite"
    path.write_bytes(b"this is not a database, just bytes" * 100)
    cache = CallCache(path)
    assert "moved aside" in capsys.readouterr().err
    assert list(tmp_path.glob("c.sqlite.corrupt-*")) and not cache.disabled
    k = cache.key("b", "m", {}, "p")
    cache.put(k, 0.25)
    assert cache.get(k) == 0.25
    cache._conn().execute("UPDATE calls SET value = ? WHERE key = ?", ("{not json", k))
    assert cache.get(k) is None and "dropped" in capsys.readouterr().err
    cache.put(k, "a string where a probability belongs")
    assert cache.get(k, lambda v: isinstance(v, float)) is None  # a row of the wrong kind is a miss
    assert cache.get(k) is None  # and it is gone
