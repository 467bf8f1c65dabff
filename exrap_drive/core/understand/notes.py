"""Jotted messages turned into sentences before they are read: lists, headings, labels, arrows.

- A bullet or a number that opens a line ("- apple -> fridge", "2) red calls -> blue") starts a
  sentence of its own; so does every line of a list of short notes.
- A short heading on a line of its own ("Deliveries:", "To do:") is dropped; a heading that is
  a condition ("When red calls:") is kept, the lines under it its actions.
- Form labels: "condition: black calls" / "action: ship its goods to green" read as "when black
  calls, ship its goods to green".
- "TV: off" is a note of the state wanted ("TV off").
- An arrow is "to" between a thing and a place ("mug -> sink", "black -> yellow": black's
  goods), and the comma between a condition and what to do ("red calls -> blue": red calls,
  goods to blue; "if the radio is on -> tv off").
- A call heading over routes ("Pickups when they call: red -> green, blue -> yellow") is a call
  of each route's source; a form ("pickup: orange / dropoff: black / when: orange calls") is one
  delivery.
- A remark in brackets that names nothing of the world and says who did what ("(the dog moves
  it, don't ask)") is dropped, and so is "(it's open)"; a bracket that limits, delays or takes
  back the order ("(only at night)", "(no, don't)") stays, to be refused.

Everything here works on the text and asks the world only which words name its things and
places, so no reading is guessed: what does not fit a shape is left as it was.
"""

from __future__ import annotations

import re

from exrap_drive.core import lexicon as lx

_BULLET = re.compile(r"^(?:\d{1,2}\s*[.):]|[-*+\u2022\u25cf\u00b7\u2023\u25e6\u2013\u2014]|\[[ xX]?\])\s*")
_ARROW = re.compile(r"\s*(?:-+>|=+>|\u2192|\u21d2|\u27f6|\u27f9|\u279c|\u27a1|\u21a6)\s*")
_ON_CALL = re.compile(r"\(\s*(?:on|upon|at|by|when|whenever|if|each|every|any)\s*(?:a\s+|each\s+|every\s+)?"
                      r"(?:it\s+|they\s+)?(?:calls?|called|requests?|requested|time it calls)\s*\)", re.I)
_ON_CALL_END = re.compile(r",?\s+(?:on|upon|per|at)\s+(?:a\s+|each\s+|every\s+|any\s+)?call\s*(?=[.!]?\s*$)",
                          re.I | re.M)
_INLINE_FORM = re.compile(r"^\s*(?:cond|condition|trigger|if|when)\s*:\s*([^.;:\n]+?)\s*[.;/|]\s*"
                          r"(?:act|action|actions|then|do)\s*:\s*([^:\n]+)$", re.I)
_CONDITION_LABELS = {"condition", "conditions", "cond", "trigger", "if", "when", "whenever", "event", "on"}
_ACTION_LABELS = {"action", "actions", "act", "do", "then", "task", "goal", "response", "what"}
_VALUE_NOTES = {"on", "off", "open", "opened", "closed", "shut"}
_END = ".!?;:,"
# Headings that judge what is under them ("Not allowed:", "Avoid:", "Wrong:"): never dropped.
_VERDICTS = lx.JUDGING | {"never", "exceptions", "no", "not", "mistakes", "careful", "warning", "problems", "issues",
                          "broken", "ignore", "old", "skip", "skipped", "hold", "done", "did", "completed", "finished",
                          "cancelled", "canceled", "scrapped", "past", "previous", "draft", "example", "examples",
                          "sample", "test", "yesterday", "last", "status", "complaints", "observations", "fyi",
                          "handled", "sorted", "fixed", "someday", "ideas", "wishlist", "future", "eventually",
                          "peeves", "hate", "current", "state", "report", "log", "history", "found", "noticed"}


def unnote(text: str, world) -> str:
    """The text with the shapes of a note written out as sentences (see the module's docstring)."""
    text = _ON_CALL.sub(", whenever it calls", text)
    text = _INLINE_FORM.sub(lambda m: f"when {m.group(1)}, {m.group(2)}", text)  # "cond: radio on. act: tv on"
    if _ARROW.search(text):  # "Red->White on call."
        text = _ON_CALL_END.sub(", whenever it calls", text)
    text = _ASIDE.sub(lambda m: _aside(m, world), text)
    if world.delivery:
        for pattern, repl in _CALL_HEAD_SAID:
            text = pattern.sub(repl, text)
        text = _speaker(text, world)
        text = _form(_call_heading(_CALL_COLON.sub(lambda m: _call_colon(m, world), text), world), world)
    if "\n" in text.strip():
        text = _lines(text, world)
    elif _BULLET.match(text.strip()) and _ARROW.search(text):
        text = _BULLET.sub("", text.strip())
    if _ARROW.search(text):
        text = _arrows(text, world)
    text = re.sub(r"(?<![\w'])([A-Za-z][\w ]{0,30}?)\s*:\s*(on|off|open|closed|shut|close)\b(?=\s*(?:[.!;,]|$))",
                  lambda m: _value_note(m, world), text)
    return re.sub(r"(?:(?<=^)|(?<=[.!;]\s))\s*([A-Za-z][\w ]{0,30}?)\s*:\s*([A-Za-z][\w ]{0,30}?)(?=\s*(?:[.!;]|$))",
                  lambda m: _place_note(m, world), text)


# "Pickups when they call:", "Routes, only when the pickup building calls:", "when they call:"
_CALL_HEAD = re.compile(r"^\s*(?:[A-Za-z]+\s*,?\s+){0,2}?(?:only\s+)?"
                        r"(?:when|whenever|if|each time|every time|as soon as)"
                        r"\s+(?:they|it|each one|one of them|either|the pickup building|the building|the caller)\s+"
                        r"(?:calls?|rings?|phones?)\s*(?::|\n)\s*", re.IGNORECASE)
# Call headings said in words: "Whenever a building calls, here's where its stuff goes: red to blue,
# ...", "Green's goods to yellow and blue's to orange, both only when they call.", and a board's line
# "Red: on call -> purple" (a building that names none reads as no building, and is refused).
_ROUTE = (r"(?:the )?[a-z]+(?: building)?(?:'s(?: goods| stuff| parcels| boxes| load)?)? (?:go |goes )?to "
          r"(?:the )?[a-z]+(?: building)?")
_CALL_HEAD_SAID = (
    (re.compile(r"^\s*(?:whenever|when|if|once) (?:a|any|each|every|one) (?:building|one|shop|place) "
                r"(?:calls|rings),?\s*here(?:'s| is) where (?:its|their|the) (?:stuff|goods|parcels|"
                r"things|boxes|load) (?:goes|go)\s*:\s*",
                re.IGNORECASE), "when they call: "),
    (re.compile(r"\b([a-z]+)( building)?\s*:\s*(?:on|upon|at|per|each|every) (?:a |each |every |any )?"
                r"(?:call|calls|called|calling|request|pickup)\s*(?:-+>|=+>|\u2192)\s*(?:to )?(?:the )?([a-z]+)\b",
                re.IGNORECASE), r"when \1 calls, take its goods to \3"),  # "Red: on call -> blue"
    (re.compile(r"^\s*(" + _ROUTE + r"(?:(?:,? and |, )" + _ROUTE + r")+),\s*"
                r"(?:both|all|each|all of them|both of them)? ?(?:only )?(?:when|whenever|if|once) "
                r"(?:they|each one|each|it) (?:calls?|rings?)\s*[.!]?\s*$",
                re.IGNORECASE), r"when they call: \1"),
)
_PAIR = re.compile(r"^\s*(?:[-*+\u2022]\s*)?(.+?)\s*(?:-+>|=+>|\u2192|\u21d2|\bto\b)\s*(.+?)\s*$", re.IGNORECASE)


def _speaker(text: str, world) -> str:
    """'Hi, this is Maria from the yellow building, the bakery. When we call, could you take our
    goods to red?': a sentence that says which building writes, and nothing else, goes; 'we',
    'us' and 'our' of the rest are that building. Left as it is where the sentence names more than
    one building, asks for anything, or nothing after it speaks as 'we'."""
    cuts = [m.end() for m in re.finditer(r"[.!?]+(?:\s+|$)", text)]
    for start, end in zip([0] + cuts, cuts):
        said = text[start:end]
        if not _INTRO.search(said) or _ASKS.search(said):
            continue
        units = [x for x in world.mentions(said) if x.kind != "punct"]
        named = {x.ent for x in units if x.kind == "ent" and x.ent in world.places}
        if len(named) != 1 or any(x.kind == "cargo" for x in units):
            continue
        at = next(k for k, x in enumerate(units) if x.kind == "ent" and x.ent in world.places)
        before = [x.w for x in units[max(0, at - 2):at]]
        after = units[at + 1].w if at + 1 < len(units) else ""
        if not (after in _PLACE_NOUNS or before[-1:] in (["from"], ["at"], ["of"]) or
                before[-2:] in (["from", "the"], ["at", "the"], ["of", "the"]) or
                after in ("", "here") and before[-1:] in (["is"], ["are"], ["the"]) or
                after == "here" and at == 0):  # "Green here."
            return text  # "This is Jack White.", "the green team": a person or a team, no building
        rest = text[end:]
        if not re.search(r"\b(?:we|us|our|ours|my|mine)\b|\bI (?:call|ring|phone|buzz)\b", rest, re.IGNORECASE):
            return text
        home = next(iter(named))
        rest = re.sub(r"\bI (call|ring|phone|buzz)\b", lambda m: f"{home} {m.group(1)}s", rest, flags=re.IGNORECASE)
        rest = re.sub(r"\b(?:our|ours|my|mine)\b", f"{home}'s", rest, flags=re.IGNORECASE)  # ("When I ring, take
        # my boxes ...": the writer speaks for the building)
        rest = re.sub(r"\b(?:we|us)\b", home, rest, flags=re.IGNORECASE)
        return text[:start] + rest
    return text


_PLACE_NOUNS = {"building", "one", "place", "site", "depot", "shop", "store", "office", "warehouse", "bakery",
                "premises", "unit"}
_INTRO = re.compile(r"^\W*(?:(?:hi|hello|hey|hiya|morning|good morning|good afternoon|dear \w+)\W+)?(?:"
                    r"this is|it's|its|it is|i am|i'm|we are|we're|greetings from|[a-z]+ (?:from|at) [a-z ]+ here|"
                    r"[a-z]+ (?:from|at) the [a-z]+ (?:shop|building|store|office|bakery)(?: again)?(?=[.!])|"
                    r"i (?:write|am writing|'m writing) on behalf of|"
                    r"(?:the )?[a-z]+(?: building| shop| store| office)? here)\b",
                    re.IGNORECASE)
_ASKS = re.compile(r"\b(?:calls?|calling|called|rings?|phones?|when|whenever|if|once|take|bring|deliver|drop|"
                   r"send|carry|move|pick|goods|stuff|parcels?|boxes|please|could|can|would|will|should|not|never|"
                   r"don't|no|only|but|until|unless)\b", re.IGNORECASE)


# "- yellow calls: to orange", "When red calls: blue.": a call, a colon, and only where its goods go
_CALL_COLON = re.compile(r"^([ \t]*(?:[-*+\u2022][ \t]*)?(?:(?:when|whenever|if)[ \t]+)?([A-Za-z' ]{1,30}?)[ \t]+"
                         r"(?:calls?|rings?|phones?))[ \t]*:[ \t]*(?:to[ \t]+)?([^.;:,\n]+?)[ \t]*([.;!]?)[ \t]*$",
                         re.IGNORECASE | re.MULTILINE)


def _call_colon(m: re.Match, world) -> str:
    """The call line with an arrow for its colon, where both sides name one building."""
    if _building(m.group(2), world) is None or _building(m.group(3), world) is None:
        return m.group(0)
    return f"{m.group(1)} -> {m.group(3)}{m.group(4)}"


def _building(phrase: str, world) -> str | None:
    """The one building a short phrase names ('red', 'the red building', "red's goods"), or None."""
    units = [x for x in world.mentions(phrase) if x.kind != "punct"]
    ents = {x.ent for x in units if x.kind == "ent" and x.ent in world.places}
    ents |= {x.owner for x in units if x.kind == "cargo" and x.owner in world.places}
    rest = [x for x in units if not x.is_ent and x.w not in lx.DETERMINERS | {"building", "'s", "goods", "stuff"}]
    return next(iter(ents)) if len(ents) == 1 and not rest else None


def _call_heading(text: str, world) -> str:
    """'Pickups when they call: red -> green, blue -> yellow': a call heading over a list of
    routes, each route a call of its own source."""
    m = _CALL_HEAD.match(text)
    if m is None:
        return text
    items = [it for it in re.split(r"\n|;|,(?!\s*and\b)|,?\s+and\s+", text[m.end():]) if it.strip(" .!")]
    out = []
    for item in items:
        pair = _PAIR.match(_BULLET.sub("", item.strip()).strip(" .!"))
        src = pair and _building(pair.group(1), world)
        dst = pair and _building(pair.group(2), world)
        if not (src and dst):
            return text
        out.append(f"When {src} calls, take its goods to {dst}.")
    return " ".join(out) if out else text


_FORM_KEYS = {"pickup": "src", "pick up": "src", "pick-up": "src", "from": "src", "source": "src", "origin": "src",
              "collect from": "src", "dropoff": "dst", "drop off": "dst", "drop-off": "dst", "to": "dst",
              "destination": "dst", "deliver to": "dst", "dest": "dst", "when": "when", "trigger": "when",
              "condition": "when"}


def _form(text: str, world) -> str:
    """'pickup: orange / dropoff: black / when: orange calls': a form of a delivery, one sentence."""
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    if len(lines) < 2:
        return text
    got: dict[str, str] = {}
    for ln in lines:
        key, colon, value = ln.partition(":")
        role = _FORM_KEYS.get(key.strip().lower())
        if not colon or role is None or role in got or not value.strip():
            return text
        got[role] = value.strip()
    if set(got) < {"src", "dst"}:
        return text
    src, dst = _building(got["src"], world), _building(got["dst"], world)
    if not (src and dst):
        return text
    order = f"take {src}'s goods to {dst}"
    return f"When {got['when'].rstrip('.')}, {order}." if "when" in got else order + "."


_ASIDE = re.compile(r"\s*\(([^()]{1,120})\)")
_TELLING = {"i", "we", "you", "he", "she", "it", "they", "i'm", "it's", "don't", "dont"}
# Words of a bracket that limit, delay or take back the order
_HOLDS = {"only", "except", "but", "until", "till", "before", "after", "later", "never", "no", "mean", "meant",
          "changed", "wait", "cancel", "cancelled", "canceled", "instead", "leave", "unless", "once", "twice",
          "again", "every", "each", "then", "first", "ones", "one", "wrong", "actually", "stop", "as", "long"}


def _aside(m: re.Match, world) -> str:
    """'(the dog moves it, don't ask)', '(I lost count)': a remark in brackets that names nothing
    of this world and says who did or said what is dropped; '(only on weekends)', '(if it's on)',
    '(yellow, not green!)' stay to be read."""
    inner = m.group(1)
    if re.fullmatch(r"\s*(?:it|they)(?:'s|'re| is| are| was| were)(?: still| already)? \w+(?:,? you know)?\s*[.!]?\s*",
                    inner, re.IGNORECASE):
        return ""  # "Close the fridge (it's open).": the state the order already assumes
    inner_checked = re.sub(r"\bdon'?t ask\b", "", inner, flags=re.IGNORECASE)
    ws = lx.words(inner_checked)
    if any(w in lx.DANGER or w in lx.DANGER_IN_CONDITION or w in lx.NEGATORS or w in _HOLDS for w in ws):
        return m.group(0)  # "(only at night, I sleep then)", "(no, don't, I'm watching it)": it says more
    units = world.mentions(inner)
    if any(x.is_ent or x.kind == "vague" for x in units) or any(
            w in lx.COND_MARKERS_FLAT or w in _VALUE_NOTES - {"on"} for w in ws) or ws[-1:] == ["on"]:
        return m.group(0)
    return "" if any(w in _TELLING for w in ws) or any(w in _TELLING for w in inner.lower().split()) else m.group(0)


def _value_note(m: re.Match, world) -> str:
    units = world.mentions(m.group(1))
    if any(x.kind == "ent" and x.ent in world.states for x in units) and \
            not any(x.kind == "w" and x.w in lx.COND_MARKERS_FLAT for x in units):
        return f"make {m.group(1)} {'closed' if m.group(2).lower() == 'close' else m.group(2)}"  # "TV: off"
    return m.group(0)


def _place_note(m: re.Match, world) -> str:
    """'Book: bookshelf.': a note of the place a thing goes to."""
    thing = [x for x in world.mentions(m.group(1)) if x.kind != "punct"]
    place = [x for x in world.mentions(m.group(2)) if x.kind != "punct"]
    if len(thing) == 1 and thing[0].kind == "ent" and thing[0].ent in world.movables and len(place) == 1 and \
            place[0].kind == "ent" and place[0].ent in world.places:
        return f"{m.group(1)} to {m.group(2)}"
    return m.group(0)


def _lines(text: str, world) -> str:
    lines = [ln.strip() for ln in text.splitlines() if ln.strip() and not _MEMO_HEAD.match(ln.strip())]
    if any(_TICKED.search(ln) for ln in lines):  # "[x] tv off", "tv off ✓": done already, never done again
        return "Done: " + " ".join(lines)
    items = [bool(_BULLET.match(ln)) and not re.match(r"^\d+\.\d", ln) for ln in lines]
    kept = [(_BULLET.sub("", ln) if item else ln, item) for ln, item in zip(lines, items)]
    lines = [ln for ln, _ in kept if ln]  # (not "2." with nothing after it)
    out: list[str] = []
    under = False  # the lines after "When the tv is on:" are its actions, one sentence
    for k, ln in enumerate(lines):
        words = lx.words(ln)
        if under and words and words[0] not in lx.COND_MARKERS_FLAT:
            out += ["and" if out[-1] not in (",",) and not out[-1].endswith(":") else "", ln]
            continue
        if under:
            out.append(".")
        under = False
        label, _, rest = ln.partition(":")
        key = label.strip().lower()
        if rest.strip() and key in _CONDITION_LABELS:
            out.append(("when " if key not in ("if", "when", "whenever") else key + " ") + rest.strip())
            out.append(",")
            continue
        if rest.strip() and key in _ACTION_LABELS and out and out[-1] == ",":
            out.append(rest.strip())
            out.append(".")
            continue
        if ln.endswith(":") and k + 1 < len(lines) and _heading(ln[:-1], world):
            continue  # "Deliveries:"
        judged = ln.endswith(":") and any(w in lx.NEGATORS or w in _VERDICTS or w in lx.NEGATING_VERBS for w in words)
        if judged and k + 1 < len(lines) and set(words) - {":"} <= _NO_RUSH and set(words) & _RUSH:
            continue  # "No rush:" / "Not urgent:": the items, in no hurry
        if judged and k + 1 < len(lines) and any(w in lx.NEGATORS for w in words) and not set(words) - {":"} <= _BANS:
            out += ["Status:"]  # "Not needed:", "Not sure:": what the list is for is no order (refused)
            under = True
            continue
        if judged and k + 1 < len(lines):
            out += [ln]  # "Never:" / "Avoid:" over its lines: it covers them all
            under = True
            continue
        if k + 1 < len(lines) and words and words[0] in ("if", "when", "whenever", "once") and \
                (ln.endswith(":") or ln[-1] not in _END and "," not in ln and not _ARROW.search(ln) and not any(
                    w in lx.ACTION_VERBS or w in ("go", "goes") for w in words[2:])):  # (not "if red rings its
                # parcels go to green": a line of its own)
            out += [ln.rstrip(":"), ","]  # "When the tv is on:" / "If the tv is on" over its actions
            under = True
            continue
        out.append(ln)
        if ln[-1] in _END:
            continue
        out.append(".")
    if under:
        out.append(".")
    return re.sub(r"\s+", " ", " ".join(out)).replace(" ,", ",").replace(" .", ".")


# A memo's header lines ("MEMORANDUM", "To: All drivers", "Re: Revised routing"): who and what it is for
_MEMO_HEAD = re.compile(r"^(?:memorandum|memo|notice|to\s*:\s*(?:all )?(?:drivers?|staff|team|everyone|vans?)|"
                        r"(?:re|subject|subj|date|cc)\s*:.*)$", re.IGNORECASE)
# A ticked item of a checklist
_TICKED = re.compile(r"^\s*\[[xX\u2713\u2714]\]|[\u2713\u2714\u2705]|~~")
# Headings that only say the items are in no hurry ("No rush:", "Not urgent:")
_RUSH = {"rush", "hurry", "urgent", "biggie", "pressure", "stress", "panic"}
_NO_RUSH = _RUSH | {"no", "not", "big", "super", "too", "at", "all", "but", "a", "in"}
# The words of a heading that forbids its items ("Never:", "Do not:", "Things to avoid:")
_BANS = {"never", "not", "no", "do", "dont", "don", "t", "avoid", "allowed", "forbidden", "banned", "prohibited",
         "things", "to", "stuff", "please", "ever", "donts", "rules", "go", "nogo", "let", "leave", "ok", "okay"}


def _heading(line: str, world) -> bool:
    ws = lx.words(line)
    units = world.mentions(line)
    if len(ws) in (4, 5) and ws[0] in _LIST_NOUNS and ws[1] == "for" and not set(ws) & _WHEN_WORDS:
        ws = ws[:1]  # "Rules for the shift:", "Jobs for the van:" (not "Jobs for Saturday:": a time)
    return 0 < len(ws) <= 3 and not any(x.kind in ("cargo", "pron") or x.kind == "ent" and (
        x.ent in world.states or x.ent in world.movables or x.ent in world.places) for x in units) and \
        not any(w in lx.COND_MARKERS_FLAT or w in lx.ACTION_VERBS - {"do"} or w in lx.DANGER or w in lx.NEGATORS
                or w in _VERDICTS for w in ws) and \
        not any(c.isdigit() for c in line)  # "To do:", "Kitchen:" (not "Evening:", "Mondays:")


# Nouns that head a list ("Rules for the shift:"), and words of a time that such a heading may set
_LIST_NOUNS = {"rules", "routes", "jobs", "runs", "instructions", "tasks", "orders", "notes"}
_WHEN_WORDS = {"today", "tonight", "tomorrow", "morning", "afternoon", "evening", "night", "weekend", "week", "later",
               "monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday", "now", "soon", "next"}


def _arrows(text: str, world) -> str:
    pieces = _ARROW.split(text)
    out = pieces[0]
    for right in pieces[1:]:
        left = re.split(r"[,;.!?:()\n]", out)[-1]
        ahead = re.split(r"[,;.!?:()\n]", right)[0]
        lead, joint = _joint(world.mentions(left), world.mentions(ahead), world)
        head = out[:len(out) - len(left)]
        before = re.split(r"[,;.!?:()\n]", head.rstrip()[:-1])[-1] if head.rstrip().endswith(",") else ""
        if before.strip() and joint.strip() in ("to", "'s goods to") and all(
                x.kind in ("ent", "cargo") or x.w in lx.DETERMINERS or x.w == "and" for x in world.mentions(before)):
            lead, joint = "", ", "  # "mug, apple -> fridge": a list before the arrow, not read as its last
        space = left[:len(left) - len(left.lstrip())] or (" " if head and lead else "")
        out = head + space + lead + left.strip() + joint + right.lstrip()
    return out


def _joint(left: list, right: list, world) -> tuple[str, str]:
    """What an arrow stands for between these two stretches: words to put before the left one,
    and the words for the arrow."""
    lw = [x for x in left if x.kind != "punct"]
    rw = [x for x in right if x.kind != "punct" and not (x.kind == "w" and x.w in lx.DETERMINERS)]
    tail = all(x.kind == "w" and x.w in ("please", "now", "too", "asap", "again") for x in rw[1:])
    later = len(rw) > 1 and rw[1].kind == "w" and rw[1].w in lx.COND_MARKERS_FLAT  # "orange -> yellow whenever ..."
    place = bool(rw) and rw[0].kind == "ent" and rw[0].ent in world.places and (tail or later)
    words = {x.w for x in lw if x.kind == "w"}
    verbs = words & (lx.ACTION_VERBS | lx.COPULAS | lx.MODALS)
    marked = bool(words & lx.COND_MARKERS_FLAT)
    stated = bool(words & lx.CALL_VALUE_WORDS) or any(
        x.kind == "w" and x.w in world.value_words and (k + 1 == len(lw) or lw[k + 1].w in ("and", "or"))
        for k, x in enumerate(lw))  # "radio on -> ...", "red calls -> ...", not "plates on the table -> ..."
    if marked or stated or verbs & lx.COPULAS:
        lead = "" if marked else "when "  # "radio on -> tv off": when the radio is on (not two orders)
        if place and world.delivery and not any(x.kind == "cargo" for x in lw):
            return lead, ", goods to "  # "red calls -> blue"
        return lead, ", "
    things = [x for x in lw if x.kind in ("ent", "cargo")]
    if things and place and verbs and not any(x.kind == "w" and x.w in lx.TO_PREPS | lx.AT_PREPS for x in lw):
        return "", " to "  # "take orange's goods -> blue", "put the cup -> sink"
    if things and not verbs and place:
        if world.delivery and len(things) == 1 and things[0].kind == "ent" and things[0].ent in world.places:
            return "", "'s goods to "  # "black -> yellow"
        return "", " to "  # "mug -> sink", "black's goods -> green"
    if things and not verbs and len(rw) >= 1 and rw[0].kind == "w" and rw[0].w in _VALUE_NOTES and tail:
        return "", " "  # "tv -> off"
    return "", ", "
