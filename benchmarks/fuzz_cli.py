"""A fuzz campaign against the command line, as a careless or hostile user would run it.

    python benchmarks/fuzz_cli.py [N_PER_KIND] [--seed S] [--jobs J]

Every input runs `exrap-drive` in its own process, in a sandbox folder, with a time limit.
Kinds: mutated scenarios, mutated network files, bad flags, damaged logs (flipped bits,
truncations), faults (SIGINT / SIGTERM / SIGKILL at random moments, two runs into one
folder, planted links, a full disk, a corrupt LM cache, a silent or non-JSON LM server), the
network command on damaged and hostile sources (`netcmd`), and shared folders (`shared`):
links planted in compare and run folders under report and --force, hostile values in
results.csv and summary.json, FIFOs as inputs, odd digits, LM timeouts, exclusive flags; and an
LM server that redirects to another origin (`lm`: the key must reach its own server only).
Each outcome is judged: a traceback (or an "internal error" line), an exit code other than
the ones that input may give, a hang (the time limit), a file written outside the output
folder. Prints the figures in the form of issue 12.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import random
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, HTTPServer
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.fuzz.mutations import (DRIVE, VICTIM, allowed_writes, mutate_network,  # noqa: E402
                                  mutate_scenario)

HOME = ('env = "home"\nprofile = "virtualhome"\ninstructions = "virtualhome"\nscale = 3\nsteps = 30\nseeds = 2\n'
        'retriever = "lexical"\n')
LIMIT_S = 120


@dataclass
class Outcome:
    kind: str
    what: str
    rc: int | None
    ok_codes: tuple[int, ...]
    stderr: str = ""
    hang: bool = False
    stray: list = field(default_factory=list)
    extra: str = ""  # a problem found by the input's own check

    @property
    def traceback(self) -> bool:
        return "Traceback" in self.stderr or "internal error" in self.stderr

    @property
    def wrong_code(self) -> bool:
        return not self.hang and self.rc not in self.ok_codes

    @property
    def refused(self) -> bool:
        return self.rc == 2 and not self.traceback


def cli(args: list[str], sandbox: Path, timeout: float = LIMIT_S, env: dict | None = None) -> tuple[int | None, str, bool]:
    """The command in a process of its own, its working folder inside the sandbox."""
    e = {**os.environ, "XDG_CACHE_HOME": str(sandbox.parent / "cache"), "PYTHONPATH": str(ROOT), **(env or {})}
    cwd = sandbox / "cwd"
    cwd.mkdir(exist_ok=True)
    try:
        r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", *args], capture_output=True, text=True,
                           cwd=cwd, timeout=timeout, env=e, stdin=subprocess.DEVNULL)
        return r.returncode, r.stderr, False
    except subprocess.TimeoutExpired as exc:
        return None, (exc.stderr or b"").decode(errors="replace") if isinstance(exc.stderr, bytes) else "", True


def judge(kind, what, sandbox, out, args, ok_codes, env=None, timeout=LIMIT_S, out_made=False,
          asked: Path | None = None) -> Outcome:
    """`asked`: an output path the user named (relative ones land in the working folder)."""
    rc, err, hang = cli(args, sandbox, timeout, env)
    allowed = [out, sandbox / "in"] + ([sandbox / "cwd" / asked] if asked is not None else [])
    stray = allowed_writes(sandbox, allowed) + ([sandbox / VICTIM] if (sandbox / VICTIM).exists() else [])
    o = Outcome(kind, what, rc, ok_codes, err, hang, stray)
    if rc == 2 and not out_made and out.exists():
        o.extra = "refused, yet the output folder was written"
    if rc == 2 and len(err.strip().splitlines()) != 1:
        o.extra = "refused in more than one line"
    return o


# -- kinds --------------------------------------------------------------------------------
def k_scenario(rng, sandbox):
    text, name = mutate_scenario(rng)
    sc = sandbox / "in" / name
    sc.write_text(text, encoding="utf-8")
    out = sandbox / "a" / "b" / "c" / "d" / "e" / "out"
    return judge("scenario", f"{name}: {text!r}"[:300], sandbox, out,
                 ["run", str(sc), "--seed", "0", "--steps", "2", "--agent", "random", "--quiet", "--out", str(out)],
                 (0, 2))


def k_network(rng, sandbox):
    net = sandbox / "in" / "net"
    what = mutate_network(rng, net, sandbox)
    sc = sandbox / "in" / "d.toml"
    sc.write_text(DRIVE.format(net=net))
    out = sandbox / "a" / "b" / "c" / "d" / "e" / "out"
    return judge("network", what, sandbox, out,
                 ["run", str(sc), "--seed", "0", "--steps", "2", "--agent", "random", "--quiet", "--out", str(out)],
                 (0, 2))


BAD = ["", " ", "-1", "0", "2147483648", "1e300", "nan", "inf", "-inf", "abc", "1.5", ",", ",,", "x" * 500,
       "../../../../elsewhere/victim", "/dev/null", "/proc/x", "openai:m@notaurl", "openai:m@http://[::1",
       "openai:@", "hf:", "hf:/nonexistent", "100000x100000", "0x0", "64x64", "3", "exrap,nobody", "low,weekly"]


def k_flags(rng, sandbox):
    sc = sandbox / "in" / "s.toml"
    sc.write_text(HOME)
    out = sandbox / "a" / "b" / "out"
    cmd = rng.choice(["run", "compare", "logs"])
    if cmd == "run":
        flag = rng.choice(["--seed", "--seeds", "--steps", "--agent", "--schedule", "--out", "--lm", "--lm-interpreter"])
        val = rng.choice(BAD)
        args = ["run", str(sc), "--steps", "2", "--seed", "0", "--quiet", "--out", str(out)]
        if flag in ("--seed", "--steps", "--out"):
            i = args.index(flag)
            del args[i:i + 2]
        if flag == "--seeds":
            args.remove("--seed"), args.remove("0")
        args += [f"{flag}={val}"]
    elif cmd == "compare":
        flag = rng.choice(["--agents", "--agent", "--schedules", "--schedule", "--scales", "--seeds", "--jobs",
                           "--steps", "--out", "--lm", "--executor"])
        val = rng.choice(BAD)
        args = ["compare", str(sc), "--agents", "random", "--schedules", "medium", "--seeds", "1", "--steps", "2",
                "--out", str(out), "--quiet"]
        real = {"--agent": "--agents", "--schedule": "--schedules"}.get(flag, flag)
        if real in args:
            i = args.index(real)
            del args[i:i + 2]
        args += [f"{flag}={val}"]
    else:
        log = make_log(sandbox)
        sub = rng.choice(["cat", "render", "recover", "metrics", "info", "events", "doctor", "diff"])
        val = rng.choice(BAD)
        args = {"cat": ["logs", "cat", str(log), rng.choice(["--start", "--end", "--topics", "--format"]) + "=" + val],
                "render": ["logs", "render", str(log), "-o", str(out / "x.gif"),
                           rng.choice(["--size", "--fps", "--start", "--end", "--follow"]) + "=" + val],
                "recover": ["logs", "recover", str(log), "-o", val if val.strip() else str(out)],
                "metrics": ["logs", "metrics", val], "info": ["logs", "info", val], "events": ["logs", "events", val],
                "doctor": ["logs", "doctor", val], "diff": ["logs", "diff", str(log), val]}[sub]
        if sub == "render":
            out.mkdir(parents=True, exist_ok=True)
        flag = f"logs {sub}"
    codes = (0, 1, 2, 3) if cmd == "logs" and flag in ("logs doctor", "logs diff", "logs recover") else (0, 2)
    asked = Path(val) if flag in ("--out", "logs recover") and val.strip() else None
    return judge("flags", f"{cmd} {flag} {args[-1]!r}"[:200], sandbox, out, args, codes, out_made=cmd == "logs",
                 asked=asked)


_LOG: dict[str, Path] = {}


def make_log(sandbox: Path) -> Path:
    """A small finished log, made once (copied into each sandbox)."""
    if "log" not in _LOG:
        d = Path(tempfile.mkdtemp(prefix="fuzz-log-"))
        sc = d / "s.toml"
        sc.write_text(HOME)
        subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(sc), "--seed", "0", "--steps", "20",
                        "--out", str(d / "o"), "--quiet"], cwd=ROOT, check=True, capture_output=True)
        _LOG["log"] = d / "o" / "exrap-medium-seed0.mcap"
    dst = sandbox / "in" / "log.mcap"
    shutil.copy(_LOG["log"], dst)
    return dst


def k_log(rng, sandbox):
    log = make_log(sandbox)
    data = bytearray(log.read_bytes())
    how = rng.choice(["flip", "flip", "flip", "truncate", "zero"])
    if how == "flip":
        i = rng.randrange(len(data))
        data[i] ^= 1 << rng.randrange(8)
        what = f"bit flipped at {i}/{len(data)}"
    elif how == "truncate":
        i = rng.randrange(len(data))
        data = data[:i]
        what = f"truncated at {i}"
    else:
        i = rng.randrange(len(data))
        data[i:i + 64] = bytes(min(64, len(data) - i))
        what = f"64 zero bytes at {i}"
    original = log.read_bytes()
    log.write_bytes(bytes(data))
    out = sandbox / "out"
    out.mkdir()
    sub = rng.choice(["info", "metrics", "doctor", "recover", "cat", "events"])
    args = ["logs", sub, str(log)] + (["-o", str(out / "r.mcap")] if sub == "recover" else [])
    # Damaged or cut: doctor must fail (1), recover must say so (3); the others warn (0) or refuse (2).
    codes = {"doctor": (1, 2), "recover": (2, 3)}.get(sub, (0, 2))
    codes = codes if sub != "recover" else (0, 2, 3)
    o = judge("logs", f"{sub}: {what}", sandbox, out, args, codes, out_made=True)
    if sub == "recover" and o.rc == 0:  # "nothing lost": then every message and record must be there
        from exrap_drive.recording.reader import read_log

        ref = sandbox / "in" / "ref.mcap"
        ref.write_bytes(original)
        a, b = read_log(ref), read_log(out / "r.mcap")
        if [(m.topic, m.log_time, m.data) for m in a.messages] != [(m.topic, m.log_time, m.data) for m in b.messages] \
                or a.metadata != b.metadata or a.attachments != b.attachments:
            o.extra = "recover said nothing was lost, yet the file differs"
    if sub in ("info", "metrics", "cat", "events") and o.rc == 0 and not any(
            w in o.stderr + "" for w in ("damaged", "unfinished")):
        # info prints its warning on stdout; check it there
        rc, text = _stdout(args, sandbox)
        if "damaged" not in text and "unfinished" not in text and "warning" not in (o.stderr + text):
            o.extra = "a damaged log read without a warning"
    return o


def _stdout(args, sandbox):
    r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", *args], capture_output=True, text=True, cwd=ROOT,
                       timeout=LIMIT_S)
    return r.returncode, r.stdout + r.stderr


def _wait_file(path: Path, min_size: int, timeout: float = 60) -> bool:
    t0 = time.time()
    while time.time() - t0 < timeout:
        if path.exists() and path.stat().st_size >= min_size:
            return True
        time.sleep(0.05)
    return False


def _children(pid: int) -> list[int]:
    out = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            with contextlib.suppress(OSError, IndexError):
                f = (d / "stat").read_text().rsplit(")", 1)[1].split()
                if int(f[1]) == pid and f[0] != "Z":
                    out.append(int(d.name))
    return out


def _alive(pid: int) -> bool:
    try:
        return (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except (OSError, IndexError):
        return False


def k_fault(rng, sandbox):
    sc = sandbox / "in" / "s.toml"
    sc.write_text(HOME)
    out = sandbox / "out"
    fault = rng.choice(["sigint-run", "sigterm-run", "sigterm3-run", "sigint-compare", "sigterm-compare",
                        "sigkill-compare", "two-compares", "symlinks", "disk-full", "lm-cache", "lm-silent",
                        "lm-notjson"])
    env = {**os.environ, "XDG_CACHE_HOME": str(sandbox.parent / "cache")}
    if fault.endswith("-run"):
        p = subprocess.Popen([sys.executable, "-m", "exrap_drive.cli", "run", str(sc), "--steps", "5000", "--out",
                              str(out), "--quiet"], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env=env)
        _wait_file(out / "exrap-medium-seed0.mcap", rng.randrange(1000, 80_000))
        sig = signal.SIGINT if fault.startswith("sigint") else signal.SIGTERM
        for _ in range(3 if fault.startswith("sigterm3") else 1):
            p.send_signal(sig)
            time.sleep(0.015)
        try:
            _, err = p.communicate(timeout=30)
            o = Outcome("fault", fault, p.returncode, (130,), err)
        except subprocess.TimeoutExpired:
            p.kill()
            return Outcome("fault", fault, None, (130,), "", hang=True)
        from exrap_drive.recording.reader import read_log

        with contextlib.suppress(Exception):
            log = read_log(out / "exrap-medium-seed0.mcap")
            if not log.complete or log.damaged:
                o.extra = "the interrupted log is not finished"
        return o
    if fault.endswith("-compare"):
        p = subprocess.Popen([sys.executable, "-m", "exrap_drive.cli", "compare", str(sc), "--agents", "exrap,greedy",
                              "--schedules", "medium", "--seeds", "4", "--jobs", "2", "--steps", "150", "--out",
                              str(out), "--quiet"], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env=env)
        _wait_file(out / "results.csv", rng.randrange(100, 400))
        time.sleep(rng.random())
        workers = _children(p.pid)
        sig = {"sigint": signal.SIGINT, "sigterm": signal.SIGTERM, "sigkill": signal.SIGKILL}[fault.split("-")[0]]
        t0 = time.time()
        p.send_signal(sig)
        try:
            _, err = p.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            p.kill()
            return Outcome("fault", fault, None, (130,), "", hang=True)
        took = time.time() - t0
        o = Outcome("fault", fault, p.returncode, (-9,) if sig == signal.SIGKILL else (130, 0), err)
        time.sleep(1.0)
        alive = [w for w in workers if _alive(w)]
        for w in alive:
            with contextlib.suppress(OSError):
                os.kill(w, signal.SIGKILL)
        if alive:
            o.extra = f"workers outlived the sweep: {alive}"
        elif sig != signal.SIGKILL and took > 3.0:
            o.extra = f"took {took:.1f} s to stop"
        elif sig != signal.SIGKILL and p.returncode == 130:
            import csv

            rows = list(csv.DictReader(open(out / "results.csv")))
            named = {Path(r["mcap"]).name for r in rows if r.get("mcap")}
            lost = [m.name for m in (out / "logs").glob("*.mcap") if m.name not in named]
            if lost:
                o.extra = f"finished logs not in results.csv: {lost}"
        return o
    if fault == "two-compares":
        args = ["compare", str(sc), "--agents", "exrap,greedy", "--schedules", "medium", "--seeds", "2", "--jobs", "2",
                "--steps", "60", "--out", str(out), "--quiet"]
        p = subprocess.Popen([sys.executable, "-m", "exrap_drive.cli", *args], cwd=ROOT, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=env)
        _wait_file(out / ".exrap-run.json", 1)
        rc2, err2, hang = cli(args, sandbox)
        p.communicate(timeout=120)
        o = Outcome("fault", fault, rc2, (2,), err2, hang)
        if p.returncode != 0:
            o.extra = f"the first sweep ended {p.returncode}"
        return o
    if fault == "symlinks":
        victim = sandbox / "elsewhere"
        victim.mkdir()
        args = ["run", str(sc), "--seed", "0", "--steps", "3", "--out", str(out), "--quiet"]
        cli(args, sandbox)
        for name in ("exrap-medium-seed0.mcap", "summary.json"):
            (out / name).unlink(missing_ok=True)
            (out / name).symlink_to(victim / name)
        (victim / "exrap-medium-seed0.mcap").write_text("precious")
        (victim / "summary.json").write_text("precious")
        rc, err, hang = cli(args, sandbox)
        o = Outcome("fault", fault, rc, (0,), err, hang)
        if any(p.read_text() != "precious" for p in victim.iterdir()):
            o.stray = [victim]
        return o
    if fault == "disk-full":
        import resource

        lim = rng.choice([0, 2000, 30_000, 200_000])

        def small():
            resource.setrlimit(resource.RLIMIT_FSIZE, (lim, lim))

        r = subprocess.run([sys.executable, "-m", "exrap_drive.cli", "run", str(sc), "--steps", "300", "--out",
                            str(out), "--quiet"], cwd=ROOT, capture_output=True, text=True, env=env, preexec_fn=small,
                           timeout=LIMIT_S)
        o = Outcome("fault", f"{fault} (files limited to {lim} bytes)", r.returncode, (0, 1), r.stderr)
        if r.returncode == 1 and len(r.stderr.strip().splitlines()) != 1:
            o.extra = "more than one line for a full disk"
        if out.exists() and [p for p in out.iterdir() if p.name.endswith(".tmp")]:
            o.extra = "a temporary file was left behind"
        return o
    if fault == "lm-cache":
        cache = sandbox.parent / "cache-bad" / "exrap-drive"
        cache.mkdir(parents=True, exist_ok=True)
        (cache / "llm-cache.sqlite").write_bytes(os.urandom(4096))
        srv, url = _server("ok")
        try:
            rc, err, hang = cli(["run", str(_lm_scenario(sandbox)), "--seed", "0", "--steps", "2", "--lm",
                                 f"openai:m@{url}", "--out", str(out), "--quiet"], sandbox,
                                env={"XDG_CACHE_HOME": str(cache.parent)})
        finally:
            srv.shutdown()
        o = Outcome("fault", fault, rc, (0,), err, hang)
        if rc == 0 and "moved aside" not in err:
            o.extra = "no notice for a corrupt cache"
        return o
    mode = "silent" if fault == "lm-silent" else "notjson"
    srv, url = _server(mode)
    try:
        rc, err, hang = cli(["run", str(_lm_scenario(sandbox)), "--seed", "0", "--steps", "2", "--lm",
                             f"openai:m@{url}", "--out", str(out), "--quiet"], sandbox, timeout=60,
                            env={"EXRAP_DRIVE_LM_TIMEOUT_S": "3"})
    finally:
        if isinstance(srv, socket.socket):
            srv.close()
        else:
            srv.shutdown()
    return Outcome("fault", fault, rc, (2,), err, hang, allowed_writes(sandbox, [sandbox / "in"]))


def _lm_scenario(sandbox):
    p = sandbox / "in" / "lm.toml"
    p.write_text('env = "home"\ninstructions = ["If the radio is off, turn it on."]\nscale = 1\nsteps = 2\n'
                 'seeds = 1\nretriever = "lexical"\n')
    return p


class _H(BaseHTTPRequestHandler):
    mode = "ok"

    def log_message(self, *a):
        pass

    def do_POST(self):
        import json

        body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        if type(self).mode == "notjson":
            self.send_response(200)
            self.end_headers()
            self.wfile.write(b"<html>no</html>")
            return
        prompts = body["prompt"] if isinstance(body["prompt"], list) else [body["prompt"]]
        choices = []
        for i, p in enumerate(prompts):
            if body.get("echo"):
                words = p.split(" ")
                offs, pos = [], 0
                for w in words:
                    offs.append(pos)
                    pos += len(w) + 1
                choices.append({"index": i, "text": "", "logprobs": {
                    "tokens": words, "token_logprobs": [None] + [-1.0] * (len(words) - 1), "text_offset": offs,
                    "top_logprobs": [{" Yes": -0.2}]}})
            elif body.get("max_tokens", 0) == 1:
                choices.append({"index": i, "text": " Yes", "logprobs": {
                    "tokens": [" Yes"], "token_logprobs": [-0.3], "text_offset": [len(p)],
                    "top_logprobs": [{" Yes": -0.3, " No": -1.5}]}})
            else:
                choices.append({"index": i, "text": '{"condition": {"subject": "radio", "relation": "is", "value":'
                                ' "off", "negated": false}, "goal": {"subject": "radio", "relation": "is", "value":'
                                ' "on", "negated": false}}'})
        data = json.dumps({"choices": choices, "usage": {"prompt_tokens": 5}}).encode()
        self.send_response(200)
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)


def _server(mode):
    if mode == "silent":
        s = socket.socket()
        s.bind(("127.0.0.1", 0))
        s.listen(16)
        return s, f"http://127.0.0.1:{s.getsockname()[1]}"
    handler = type("H", (_H,), {"mode": mode})
    srv = HTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    return srv, f"http://127.0.0.1:{srv.server_address[1]}"



# -- the LM client's key (issue 20) -----------------------------------------------------------
class _Seen(_H):
    """Records who was sent which Authorization; `hops` maps a path to where it redirects."""
    seen: list = []
    hops: dict = {}
    code = 302

    def do_POST(self):
        type(self).seen.append((self.server.server_port, self.headers.get("Authorization"),
                                self.path.split("?")[0]))
        hop = type(self).hops.get(self.path.split("?")[0])
        if hop is None:
            return super().do_POST()
        self.rfile.read(int(self.headers.get("Content-Length") or 0))
        self.send_response(type(self).code)
        self.send_header("Location", hop)
        self.send_header("Content-Length", "0")
        self.end_headers()

    def do_GET(self):  # a 301-303 turns the POST into a GET: recorded, then refused
        type(self).seen.append((self.server.server_port, self.headers.get("Authorization"),
                                self.path.split("?")[0]))
        self.send_response(405)
        self.send_header("Content-Length", "0")
        self.end_headers()


def k_lm(rng, sandbox):
    """A server that redirects, once or through a chain, to another origin (another port,
    `localhost` for 127.0.0.1, a scheme-relative or upper-case location): the key, given as
    OPENAI_API_KEY or as the URL's user info, must reach its own server and no other, and
    must not be written to any file or message."""
    key = f"SECRET-{rng.randrange(10**9)}"
    handler = type("S", (_Seen,), {"seen": [], "hops": {}, "code": rng.choice([301, 302, 302, 303, 303, 307, 308])})
    a, b = HTTPServer(("127.0.0.1", 0), handler), HTTPServer(("127.0.0.1", 0), handler)
    for srv in (a, b):
        threading.Thread(target=srv.serve_forever, daemon=True).start()
    pa, pb = a.server_address[1], b.server_address[1]
    away = rng.choice([f"http://127.0.0.1:{pb}/v1/completions", f"//127.0.0.1:{pb}/v1/completions",
                       f"HTTP://127.0.0.1:{pb}/v1/completions", f"http://localhost:{pa}/v1/completions",
                       f"http://user:other@127.0.0.1:{pb}/v1/completions"])
    chain = rng.random() < 0.5
    handler.hops["/v1/completions"] = "/v1/hop" if chain else away  # a same-origin hop first, then away
    if chain:
        handler.hops["/v1/hop"] = away
    if "localhost" in away:  # the same port under another name is another origin: it must not get the key
        handler.hops["/v1/completions" if not chain else "/v1/hop"] = away.replace("/v1/completions", "/v1/end")
    by_url = rng.random() < 0.5
    url = f"http://{key}@127.0.0.1:{pa}" if by_url else f"http://127.0.0.1:{pa}"
    out = sandbox / "out"
    env = {"EXRAP_DRIVE_LM_TIMEOUT_S": "5", **({} if by_url else {"OPENAI_API_KEY": key})}
    try:
        o = judge("lm", f"{handler.code} to {away.replace(str(pb), 'B').replace(str(pa), 'A')}"
                  f"{' via a same-origin hop' if chain else ''}, key by {'URL' if by_url else 'env'}",
                  sandbox, out, ["run", str(_lm_scenario(sandbox)), "--seed", "0", "--steps", "2", "--lm",
                                 f"openai:m@{url}", "--out", str(out), "--quiet"], (0, 1, 2), env=env)
    finally:
        a.shutdown()
        b.shutdown()
    if "localhost" in away:
        own = [auth for port, auth, path in handler.seen if path != "/v1/end"]
        other = [auth for port, auth, path in handler.seen if path == "/v1/end"]
    else:
        own = [auth for port, auth, _ in handler.seen if port == pa]
        other = [auth for port, auth, _ in handler.seen if port == pb]
    if f"Bearer {key}" not in own:
        o.extra = "campaign check failed: the key never reached its own server"
    elif any(auth and key in auth for auth in other):
        o.extra = "the API key was sent to another origin"
    elif key in o.stderr or any(key.encode() in f.read_bytes() for f in out.rglob("*") if f.is_file()):
        o.extra = "the API key was written to a message or a file"
    return o

# -- the network command (issue 18) -------------------------------------------------------------
def _flip(data: bytes, rng) -> bytes:
    b = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        b[rng.randrange(len(b))] = rng.randrange(256)
    return bytes(b)


def _netcmd_source(rng, d: Path) -> Path:
    """A source for `exrap-drive network`: valid, damaged, or hostile."""
    from tests.envs.osm_town import write_town

    grid = (GRID4_NET).read_bytes()
    pick = rng.randrange(9)
    if pick == 0:
        return _w(d / "g.net.xml", grid)
    if pick == 1:
        return _w(d / "t.net.xml", grid[: rng.randrange(len(grid))])
    if pick == 2:
        return _w(d / "f.net.xml", _flip(grid, rng))
    if pick == 3:
        osm = write_town(d / "town.osm", rng.randrange(50))
        if rng.random() < 0.4:
            osm.write_bytes(_flip(osm.read_bytes(), rng))
        return osm
    if pick == 4:
        return _w(d / "r.net.xml", b"<routes/>")
    if pick == 5:
        return _w(d / "z.net.xml.gz", b"not gzip")
    # a .sumocfg: its net-file may be missing, a folder, elsewhere; its files may write or include
    _w(d / "city.net.xml", grid)
    route = rng.choice(['<routes><vehicle id="v" depart="0"><route edges="A0A1 A1A2"/></vehicle></routes>',
                        '<routes><edgeData id="x" file="../../elsewhere/victim.xml"/></routes>',
                        '<routes><vType id="t"><param key="has.ssm.device" value="true"/></vType></routes>',
                        '<routes><include href="/etc/passwd"/></routes>', "garbage"])
    add = rng.choice(['<additional><vType id="slow" maxSpeed="5"/></additional>',
                      '<additional><e1Detector id="d" lane="A0A1_0" pos="5" period="60" '
                      'file="../../elsewhere/victim.xml"/></additional>',
                      '<additional><vType id="DEFAULT_VEHTYPE" vClass="bus"/></additional>'])
    _w(d / "r.rou.xml", route.encode())
    _w(d / "a.add.xml", add.encode())
    net = rng.choice(["city.net.xml", "missing.net.xml", "../elsewhere", "city.net.xml,city.net.xml", ""])
    return _w(d / "run.sumocfg", (f'<configuration><input><net-file value="{net}"/><route-files value="r.rou.xml"/>'
                                  '<additional-files value="a.add.xml,gone.add.xml"/></input></configuration>').encode())


def _w(p: Path, data: bytes) -> Path:
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_bytes(data)
    return p


def k_netcmd(rng, sandbox):
    src = _netcmd_source(rng, sandbox / "in")
    out = sandbox / "a" / "b" / "made"
    args = ["network", str(src), "--out", str(out)]
    for flag, values in (("--buildings", ["2", "3", "5", "64", "0", "-3", "1.5", "x"]),
                         ("--names", ["colours", "osm", "red,blue", "Red,blue", "a,a", "the,goods", ""]),
                         ("--max-skills", ["1", "4", "10", "0", "nan"]), ("--seed", ["0", "7", "-1", "x"]),
                         ("--licence", ["MIT", str(sandbox / "in"), "/dev/null"])):
        if rng.random() < 0.3:
            args += [flag, rng.choice(values)]
    if rng.random() < 0.15:
        args += ["--center", rng.choice(["100,100", "nan,1", "a,b", "1"]), "--radius", rng.choice(["500", "-1", "inf"])]
    o = judge("netcmd", " ".join(args[1:])[:300], sandbox, out, args, (0, 2))
    left = list((sandbox / "a").rglob("*")) if (sandbox / "a").exists() else []
    if o.rc == 2 and left:
        o.extra = f"refused, yet {len(left)} thing(s) were left where --out was"
    return o


# -- shared folders, hostile files and planted links (issue 20) -------------------------------------
def _compare_folder(sandbox: Path) -> Path:
    """A small finished compare folder, made once (copied into each sandbox)."""
    if "cmp" not in _LOG:
        d = Path(tempfile.mkdtemp(prefix="fuzz-cmp-"))
        sc = d / "s.toml"
        sc.write_text(HOME)
        subprocess.run([sys.executable, "-m", "exrap_drive.cli", "compare", str(sc), "--agents", "exrap,random",
                        "--schedules", "high", "--seeds", "1", "--no-gifs", "--quiet", "--out", str(d / "c")],
                       cwd=ROOT, check=True, capture_output=True)
        _LOG["cmp"] = d / "c"
    dst = sandbox / "c"
    shutil.copytree(_LOG["cmp"], dst, symlinks=True, ignore=shutil.ignore_patterns(".exrap-lock"))
    return dst


def k_shared(rng, sandbox):
    victim = sandbox / "in" / "elsewhere" / "precious.txt"  # planted on purpose: must stay as it is
    victim.parent.mkdir(parents=True, exist_ok=True)
    pick = rng.randrange(6)
    if pick in (0, 1):  # planted links in a compare folder, then report or compare --resume
        c = _compare_folder(sandbox)
        name = rng.choice(["table.md", "report.html", "films", "summary.json", "logs", ".report.html.x.exrap-tmp"])
        target = victim if name not in ("films", "logs") else victim.parent
        if not target.exists():
            target.write_text("precious")
        p = c / name
        if p.is_dir() and not p.is_symlink():
            shutil.rmtree(p)
        else:
            p.unlink(missing_ok=True)
        p.symlink_to(target)
        args = ["report", str(c)] + (["--no-gifs"] if rng.random() < 0.5 else [])
        o = judge("shared", f"report with {name} linked out", sandbox, c, args, (0, 1, 2), out_made=True)
        if victim.exists() and victim.read_text() != "precious":
            o.extra = f"wrote through the planted {name}"
        return o
    if pick == 2:  # hostile values in results.csv or summary.json
        import csv

        c = _compare_folder(sandbox)
        if rng.random() < 0.5:
            rows = list(csv.DictReader(open(c / "results.csv")))
            col = rng.choice(["sr", "ps", "mcap", "seed", "scale", "status", "agent"])
            rows[0][col] = rng.choice(["abc", "nan", "-1", "1e308", "javascript:alert(1)//x.mcap", "²", "", "../../x"])
            with open(c / "results.csv", "w", newline="") as fh:
                wr = csv.DictWriter(fh, fieldnames=list(rows[0]))
                wr.writeheader()
                wr.writerows(rows)
            what = f"results.csv {col}={rows[0][col]!r}"
        else:
            import json as _json

            data = _json.loads((c / "summary.json").read_text())
            key = rng.choice(["agents", "schedules", "scales", "seeds", "scenario"])
            data[key] = rng.choice([None, "x", 5, 1_000_000_000, ["x"], [10**9], [], {"a": 1}])
            (c / "summary.json").write_text(_json.dumps(data))
            what = f"summary.json {key}={data[key]!r}"
        o = judge("shared", what, sandbox, c, ["report", str(c), "--no-gifs"], (0, 2), out_made=True)
        if "href='javascript" in (c / "report.html").read_text(errors="replace"):
            o.extra = "a javascript: link in report.html"
        return o
    if pick == 3:  # --force over a run folder with links planted at logs/ and films/ and a user's .tmp
        sc = sandbox / "in" / "s.toml"
        sc.write_text(HOME)
        out = sandbox / "out"
        base = ["run", str(sc), "--seed", "0", "--steps", "2", "--quiet", "--out", str(out)]
        cli(base, sandbox)
        victim.write_text("precious")
        for name in rng.sample(["logs", "films", "exrap-medium-seed0.mcap", "summary.json"], 2):
            p = out / name
            p.unlink(missing_ok=True)
            p.symlink_to(victim.parent if name in ("logs", "films") else victim)
        (out / ".draft.tmp").write_text("mine")
        o = judge("shared", "run --force with planted links", sandbox, out, [*base, "--force"], (0,), out_made=True)
        if victim.read_text() != "precious" or not (out / ".draft.tmp").exists():
            o.extra = "--force deleted or wrote what is not its own"
        return o
    if pick == 4:  # a FIFO where an input file belongs
        net = sandbox / "in" / "net"
        shutil.copytree(GRID4_NET.parent, net)
        victim_name = rng.choice(["grid4x4.net.xml", "buildings.add.xml"])
        (net / victim_name).unlink()
        os.mkfifo(net / victim_name)
        sc = sandbox / "in" / "d.toml"
        sc.write_text(DRIVE.format(net=net))
        out = sandbox / "out"
        return judge("shared", f"a FIFO as {victim_name}", sandbox, out,
                     ["run", str(sc), "--seed", "0", "--steps", "2", "--quiet", "--out", str(out)], (2,), timeout=60)
    sc = sandbox / "in" / "s.toml"  # odd digits, timeouts, flags that exclude each other
    sc.write_text(HOME)
    out = sandbox / "out"
    args, env = ["run", str(sc), "--steps", "2", "--quiet", "--out", str(out)], None
    case = rng.randrange(3)
    if case == 0:
        args += ["--seeds", rng.choice(["²", "١٢", "1-²", "٣", "3​"])]
    elif case == 1:
        args += ["--seed", "0", "--lm", "openai:m@http://127.0.0.1:9"]
        env = {"EXRAP_DRIVE_LM_TIMEOUT_S": rng.choice(["nan", "inf", "-1", "0", "abc", "1e400"])}
    else:
        args += ["--seed", "0", "--resume", "--force"]
    return judge("shared", " ".join(args[5:]) + (f" {env}" if env else ""), sandbox, out, args, (2,), env=env)


GRID4_NET = ROOT / "networks" / "grid4x4" / "grid4x4.net.xml"
KINDS = {"scenario": k_scenario, "network": k_network, "flags": k_flags, "logs": k_log, "fault": k_fault,
         "netcmd": k_netcmd, "shared": k_shared, "lm": k_lm}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("n", type=int, nargs="?", default=100, help="inputs per kind (faults: a fifth of it)")
    ap.add_argument("--seed", type=int, default=12)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--kinds", default=",".join(KINDS))
    a = ap.parse_args()
    os.environ.setdefault("SUMO_HOME", __import__("sumo").SUMO_HOME)
    root = Path(tempfile.mkdtemp(prefix="exrap-fuzz-"))
    plan = []
    for kind in a.kinds.split(","):
        n = max(1, a.n // 5) if kind == "fault" else a.n
        plan += [(kind, i) for i in range(n)]
    make_log(_first_sandbox(root))
    results: list[Outcome] = []
    t0 = time.time()

    def one(item):
        kind, i = item
        rng = random.Random(f"{a.seed}-{kind}-{i}")
        sandbox = root / f"{kind}-{i}"
        (sandbox / "in").mkdir(parents=True)
        try:
            return KINDS[kind](rng, sandbox)
        except Exception as exc:  # noqa: BLE001 (the campaign's own failure, reported)
            return Outcome(kind, f"campaign error: {type(exc).__name__}: {exc}", None, (), extra="campaign error")
        finally:
            shutil.rmtree(sandbox, ignore_errors=True)

    with ThreadPoolExecutor(a.jobs) as pool:
        for o in pool.map(one, plan):
            results.append(o)
            bad = o.traceback or o.wrong_code or o.hang or o.stray or o.extra
            if bad:
                print(f"PROBLEM [{o.kind}] {o.what}: rc={o.rc} hang={o.hang} stray={o.stray} {o.extra}\n"
                      f"    {o.stderr.strip()[-400:]}", flush=True)
    wall = time.time() - t0
    inputs = [o for o in results if o.kind != "fault"]
    faults = [o for o in results if o.kind == "fault"]
    print(f"\nfuzz campaign, seed {a.seed}: {len(inputs)} bad inputs and {len(faults)} faults in {wall / 60:.1f} min")
    for kind in KINDS:
        rs = [o for o in results if o.kind == kind]
        if rs:
            print(f"  {kind:<9} {len(rs):>4} tried, {sum(o.refused for o in rs):>4} refused with exit 2,"
                  f" {sum(o.rc == 0 for o in rs):>4} exit 0")
    print(f"- {sum(o.refused for o in inputs)} inputs were refused cleanly with exit 2"
          f" ({sum(o.rc == 0 for o in inputs)} were valid and ran, exit 0; logs commands exit 1/3 on damage).")
    print(f"- {sum(o.traceback for o in results)} ended in a Python traceback.")
    print(f"- {sum(o.wrong_code for o in results)} got the wrong exit code.")
    print(f"- {sum(o.hang for o in results)} hung.")
    print(f"- {sum(bool(o.stray) for o in results)} wrote outside the output folder;"
          f" {sum(bool(o.extra) for o in results)} failed their own check (data lost, log unfinished, ...).")


def _first_sandbox(root: Path) -> Path:
    s = root / "log-maker"
    (s / "in").mkdir(parents=True)
    return s


if __name__ == "__main__":
    main()
