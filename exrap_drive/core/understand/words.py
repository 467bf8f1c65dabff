"""Stage 1, words and mentions: the world's word tables and a sentence's units.

`World` holds what the vocabulary says (places, things that move, the states each thing can be
in and the ones a skill can set, the words for each state value, the names of things) and turns
a sentence into `Unit`s: words, and the mentions of the world's entities found from the
vocabulary alone (entity names, aliases, names written in two words, "the black building",
"its goods", "purple's parcel", "something to read").
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from exrap_drive.core import lexicon as lx
from exrap_drive.core.types import Vocabulary
from exrap_drive.core.understand.forms import POLITE_WORDS, unwrap
from exrap_drive.core.understand.spelling import Speller, english, slips

REF = "<ref>"  # a pronoun, resolved against the other half of the clause
NONE = "<none>"  # no subject named at all ("turn on"): the condition's, if it has one


@dataclass
class Unit:
    """A word of a sentence, or a mention of an entity (several words merged)."""

    w: str  # surface word ("" for a merged mention)
    n: str  # normal form
    kind: str = "w"  # w | ent | cargo | pron | poss | vague | punct
    ent: str | None = None
    owner: str | None = None  # cargo: the place whose goods, or REF
    text: str = ""

    @property
    def is_ent(self) -> bool:
        return self.kind in ("ent", "vague", "cargo")


class World:
    """The vocabulary's tables, built once per interpreter."""

    def __init__(self, vocab: Vocabulary):
        self.vocab = v = vocab
        self.delivery = bool(v.cargo_of)
        self.places = set(v.place_relation)
        values = frozenset().union(*v.exclusive_groups) if v.exclusive_groups else frozenset()
        self.values = values
        if v.movables:
            self.movables = set(v.movables)
        elif self.delivery:
            self.movables = set(v.cargo_of.values())
        else:
            self.movables = set(v.home_of) or {e for e in v.entities if e not in self.places and e != v.agent}
        if v.states_of:
            self.states = {e: frozenset(s) for e, s in v.states_of.items()}
        elif self.delivery:
            self.states = {p: values for p in v.cargo_of}
        else:
            self.states = {e: values for e in v.entities}
        if v.settable:
            self.settable = {e: frozenset(s) for e, s in v.settable.items()}
        elif self.delivery:
            self.settable = {}
        else:
            self.settable = dict(self.states)
        self.owner_of = {g: p for p, g in v.cargo_of.items()}
        # rooms: where things are, which no skill puts anything in and nothing observes
        self.rooms = {e for e in v.entities if e not in self.places | self.movables | set(self.states)
                      | set(v.descriptions) and e != v.agent and not self.delivery}
        self._build_words()
        self._build_aliases()
        self._build_speller()

    def _build_words(self) -> None:
        v = self.vocab
        table: dict[str, set[str]] = {}

        def add(word: str, value: str) -> None:
            for w in lx.words(word):
                table.setdefault(lx.norm(w), set()).add(value)

        for value in self.values:
            add(value, value)
            for syn in lx.VALUE_SYNONYMS.get(value, ()):
                add(syn, value)
        for word, value in v.state_words.items():
            if value in self.values:
                add(word, value)
                # A world's own word for a value brings that value's synonyms along.
                for name, syns in lx.VALUE_SYNONYMS.items():
                    if lx.norm(word) in {lx.norm(s) for s in syns} and name not in self.values:
                        for syn in syns:
                            add(syn, value)
        if "on" in self.values and "calling" not in self.values:
            for word in lx.SOUND_WORDS:
                add(word, "on")
        self.value_words = {w: frozenset(s) for w, s in table.items()}
        self.call_values = self.value_words.get("call", frozenset())
        # The world's own word for its goods ("goods_green" -> "goods").
        cargo_words = set(lx.CARGO_NOUNS)
        for place, goods in v.cargo_of.items():
            rest = [w for w in lx.words(goods) if w not in lx.words(place)]
            cargo_words.update(lx.norm(w) for w in rest)
        self.cargo_words = {lx.norm(w) for w in cargo_words}

    def _build_aliases(self) -> None:
        v = self.vocab
        aliases: dict[tuple[str, ...], str] = {}

        def add(phrase: str, ent: str) -> None:
            key = tuple(lx.norm(w) for w in lx.words(phrase))
            if key and key not in aliases and not (len(key) == 1 and key[0] in _GRAMMAR_WORDS):
                aliases[key] = ent

        relevant = self.places | self.movables | set(self.states) | set(v.descriptions)
        relevant -= set(v.cargo_of.values())
        for ent in v.entities:
            if ent in relevant or (not self.delivery and ent.isalpha() and ent != v.agent):
                add(ent, ent)
        for word, ent in v.object_types.items():
            if ent in relevant or ent in v.entities:
                add(word, ent)
        if not self.delivery:  # the words people use for household things
            for ent, syns in lx.ENTITY_SYNONYMS.items():
                if ent in relevant:
                    for phrase in syns:
                        add(phrase, ent)
        spoken = set(aliases)  # the names as people write them (not the splits below)
        for ent in sorted(relevant):
            if ent.isalpha() and len(ent) >= 6:  # "coffee table" for coffeetable
                for k in range(3, len(ent) - 2):
                    add(f"{ent[:k]} {ent[k:]}", ent)
        if self.delivery:
            for place in self.places:
                for noun in lx.PLACE_NOUNS:
                    add(f"{place} {noun}", place)
                    if noun not in ("destination", "customer", "client"):  # (red's customer is not red)
                        add(f"{place} 's {noun}", place)
                    add(f"{place} coloured {noun}", place)
                    add(f"{place} colored {noun}", place)
                add(f"building {place}", place)
        self._aliases = aliases
        self._spoken = spoken | {key for key in aliases if len(key) > 1 and key[-1] in lx.PLACE_NOUNS}
        self._max_alias = max((len(a) for a in aliases), default=1)

    def _build_speller(self) -> None:
        known = set(self.value_words) | self.cargo_words | _GRAMMAR_WORDS | _VAGUE_STOP
        meaning: dict[str, str] = {}
        for key in self._spoken:
            known.update(key)
            if len(key) == 1:
                meaning[key[0]] = self._aliases[key]
        for w, vals in self.value_words.items():
            meaning.setdefault(w, "/".join(sorted(vals)))
        for name in dir(lx):
            table = getattr(lx, name)
            if isinstance(table, (set, frozenset)):
                known.update(x for x in table if isinstance(x, str))
            elif isinstance(table, dict):
                known.update(x for x in table if isinstance(x, str))
            elif isinstance(table, tuple):
                for x in table:
                    if isinstance(x, tuple):
                        known.update(y for y in x if isinstance(y, str))
        for syns in lx.ENTITY_SYNONYMS.values():
            for phrase in syns:
                known.update(lx.words(phrase))
        known |= _NOT_NOUNS
        self.known = {lx.norm(w) for w in known} | known
        short = {w for key in self._spoken for w in key} | set(self.value_words) | lx.COMMON_WORDS | lx.CARGO_NOUNS | \
            {w for m in lx.COND_MARKERS for w in m} | POLITE_WORDS  # "cna you": can
        verbs = {w for w in lx.ACTION_VERBS if len(w) <= 4}  # "mvoe": a swap only ("cat" is no "cart")
        prefer = {w for key in self._spoken if len(key) == 1 for w in key} | set(self.value_words) | lx.ACTION_VERBS
        self.speller = Speller(self.known, meaning, short, verbs, prefer)

    def observes(self) -> str:
        """What conditions can speak of, for a message."""
        values = sorted(self.values)
        where = " and where things are" if self.movables and not self.delivery else ""
        return f"{'/'.join(values)}{where}"

    def is_known(self, word: str) -> bool:
        """Whether some word list (or an inflection of a listed word) has the word."""
        return word in self.known or lx.norm(word) in self.known or \
            any(len(s) >= 4 and s in self.known for s in stems(word))

    def spell(self, word: str) -> str:
        """The word, or the known word it is a slip of (inflections of known words stay)."""
        if not word.isalpha() or self.is_known(word):
            return word
        if len(word) >= 4 and word in english():
            return self._sounds_like(word) or word  # a word of its own ("cold"), no slip of another
        fixed = self._abbreviated(word) or self.speller.correct(word)
        if fixed and fixed in lx.CARGO_NOUNS and word in english():
            fixed = None  # "the god" is no slip of "goods"
        return fixed or self._sounds_like(word) or word

    def thing_slip(self, word: str, before: str | None) -> str | None:
        """'the self' -> shelf, 'the fringe' -> fridge: an English word after a determiner (or
        before which a name's first word stands: 'kitchen tale') that is one slip from the name of
        a thing of the world and from no other word of the lists."""
        if len(word) < 4 or word not in english() or self.is_known(word):
            return None
        second = {w for w in self._second_words.get(before, ()) if slips(word, w, 1) <= 1}
        if len(second) == 1:
            return next(iter(second))  # "the coffee stable": the second word of a two-word name
        fixed = self.speller.correct(word)
        if not fixed or not ((fixed,) in self._aliases and before in lx.DETERMINERS | {"my", "your", "our"} or
                             before is not None and (before, fixed) in self._aliases):
            return None
        return fixed

    def _abbreviated(self, word: str) -> str | None:
        """'blk' -> black, 'yllw' -> yellow, 'orng' -> orange: a place name of a delivery world
        written as its first letter and its consonants, three letters at least, the first two
        of them among them, and of one name only."""
        if not self.delivery or len(word) < 3 or any(ch in "aeiou" for ch in word[1:]) or word in english():
            return None  # ("org" is no orange)
        hits = []
        for p in self.places:
            skeleton = p[:1] + "".join(ch for ch in p[1:] if ch not in "aeiou")
            if p.isalpha() and word[:2] == skeleton[:2] and _in_order(word, skeleton):
                hits.append(p)
        return hits[0] if len(hits) == 1 else None

    def _sounds_like(self, word: str) -> str | None:
        """'plait' -> plate, 'fone' -> phone: a word that sounds like the one name of a thing of
        this world (the same consonants by sound, the same first vowel, two slips at most)."""
        if len(word) < 4:
            return None
        key = _sound(word)
        hits = {n for n in self._names if _sound(n) == key and _first_vowel(n) == _first_vowel(word)
                and slips(word, n, 2) <= 2}
        return next(iter(hits)) if len(hits) == 1 else None

    @cached_property
    def _second_words(self) -> dict[str, set[str]]:
        """The second words of two-word names, by their first ('coffee' -> {'table'})."""
        out: dict[str, set[str]] = {}
        for k in self._aliases:
            if len(k) == 2:
                out.setdefault(k[0], set()).add(k[1])
        return out

    @cached_property
    def _names(self) -> frozenset[str]:
        return frozenset(k[0] for k in self._aliases if len(k) == 1 and k[0].isalpha() and len(k[0]) >= 4)

    # -- a sentence's units ----------------------------------------------------------------
    def mentions(self, text: str) -> list[Unit]:
        """The units of a sentence: words (misspellings corrected) and entity mentions."""
        raw = [p for w in lx.words(text) for p in self._segment(w)]
        ws = [self.spell(w) for w in raw]
        for i, w in enumerate(raw):  # "put the book on the self": a real word in a thing's place
            if ws[i] == w and i:
                ws[i] = self.thing_slip(w, ws[i - 1]) or w
        for i, w in enumerate(ws):
            if w != raw[i] and (w,) in self._aliases and any(
                    0 <= j < len(raw) and (raw[j],) in self._aliases for j in (i - 1, i + 1)) and not (
                    i and (ws[i - 1], w) in self._aliases or i + 1 < len(raw) and (w, raw[i + 1]) in self._aliases):
                ws[i] = raw[i]  # "the phone charger": no slip into another thing beside a thing
            elif w == "of" and i and raw[i - 1] in ("it", "them") and (i + 1 == len(raw) or raw[i + 1] in lx.PUNCT):
                ws[i] = "off"  # "turn it of."
            elif w == "of" and i and ws[i - 1] in ("turn", "switch", "shut", "turned", "switched", "power"):
                ws[i] = "off"  # "turn of the computer"
        ws = self._of_the(ws)
        ws = unwrap(ws, lambda w: (lx.norm(w),) in self._aliases)
        ns = [lx.norm(w) for w in ws]
        out: list[Unit] = []
        i = 0
        while i < len(ws):
            for k in range(min(self._max_alias, len(ws) - i), 0, -1):
                ent = self._aliases.get(tuple(ns[i:i + k]))
                if ent is not None and k > 1 and ns[i + k - 1] == "stop" and i + k < len(ws) \
                        and ws[i + k].endswith("ing"):
                    ent = None  # "when yellow stops calling": a verb, not "the yellow stop"
                if ent is not None:
                    out.append(Unit("", ent, "ent", ent, text=" ".join(ws[i:i + k])))
                    i += k
                    break
            else:
                w = ws[i]
                if w in lx.PUNCT:
                    out.append(Unit(w, w, "punct"))
                elif w in lx.PRONOUNS:
                    out.append(Unit(w, w, "pron"))
                else:
                    out.append(Unit(w, ns[i]))
                i += 1
        out = self._compounds(out)
        if not self.delivery:  # a delivery world's only things are its goods
            out = self._vague(out)
        out = self._possessives(out)
        if self.delivery:
            out = self._cargo(out)
        return out

    def _of_the(self, ws: list[str]) -> list[str]:
        """'the table of the kitchen' -> the kitchen table: a name of two words said the other way
        round with 'of' (as speakers of many languages say it)."""
        out = list(ws)
        for i in range(len(out) - 2, -1, -1):
            if i + 2 >= len(out) or out[i + 1] != "of":
                continue
            j = i + 2 + (out[i + 2] in ("the", "a"))
            if j < len(out) and (lx.norm(out[j]), lx.norm(out[i])) in self._aliases and \
                    (lx.norm(out[i]),) not in self._aliases:
                out[i:j + 1] = [out[j], out[i]]
        return out

    def _segment(self, word: str) -> list[str]:
        """'putthebookbackontheshelf' -> put the book back on the shelf: a long word of no
        language, written without its spaces, cut into the fewest words this world knows (each of
        two letters or more, or 'a'/'i'), three or more of them and one a name or a state of this
        world; the word itself where no such cut exists."""
        if len(word) < 9 or not word.isalpha() or self.is_known(word) or self.speller.correct(word):
            return [word]
        vocab = self._segments
        best: list[list[str] | None] = [[]] + [None] * len(word)
        for end in range(1, len(word) + 1):
            for start in range(max(0, end - 14), end):
                piece = word[start:end]
                if best[start] is None or piece not in vocab:
                    continue
                cand = best[start] + [piece]
                if best[end] is None or len(cand) < len(best[end]):
                    best[end] = cand
        cut = best[len(word)]
        named = cut and any((p,) in self._aliases or p in self.value_words for p in cut)
        return cut if cut and len(cut) >= 3 and named else [word]  # (not "whichever": which ever)

    @cached_property
    def _segments(self) -> frozenset[str]:
        return frozenset(w for w in self.known if w.isalpha() and w.islower() and (len(w) > 1 or w in ("a", "i")))

    def _compounds(self, units: list[Unit]) -> list[Unit]:
        """'the bedroom wardrobe': a room before a thing names the thing; 'the phone charger', 'the
        paper towels', 'the white van': a thing before another noun is not that thing (marked, and
        refused by the clauses); 'the alarm goes off': an alarm that rings."""
        out: list[Unit] = []
        for i, u in enumerate(units):
            nxt = units[i + 1] if i + 1 < len(units) else None
            if u.kind == "ent" and nxt is not None and nxt.kind == "ent" and u.ent in self.rooms:
                continue
            after = units[i + 2] if i + 2 < len(units) else None
            if u.kind == "ent" and nxt is not None and u.ent not in self.rooms and self._modifies(u, nxt, after):
                u = Unit(u.w, u.n, "modified", u.ent, text=f"{u.text} {nxt.text or nxt.w}")
            before = out[-1] if out else None
            if u.kind == "ent" and u.ent in self.movables and not self.delivery and before is not None and \
                    before.kind == "w" and before.w in _NOT_THIS.get(u.ent, ()):
                out.pop()  # "the licence plate", "the toilet paper": another thing of the same word
                u = Unit(u.w, u.n, "modified", u.ent, text=f"{before.w} {u.text}")
            elif u.kind == "ent" and u.ent in self.movables and not self.delivery and before is not None and \
                    before.kind == "w" and (before.w in _PICKING or before.w in ("left", "right", "top", "bottom") and
                                            len(out) > 1 and out[-2].w in lx.DETERMINERS):
                out.pop()  # "the bigger mug", "another plate", "the left mug": one of several
                u = Unit(u.w, u.n, "picked", u.ent, text=f"{before.w} {u.text}")
            colour = self.delivery and u.kind == "w" and u.w in lx.COLOURS and (u.w,) not in self._aliases
            if self.delivery and u.kind == "w" and u.w.isalpha() and (u.w not in self.known or colour) and \
                    nxt is not None and nxt.kind == "w" and \
                    nxt.n in lx.PLACE_NOUNS - {"one", "place", "spot", "point", "stop"}:
                u = Unit(u.w, u.n, "noplace", None, text=f"{u.w} {nxt.w}")  # "the pink building"
            elif colour and (
                    nxt is not None and (nxt.w in lx.VALUE_SYNONYMS["calling"] or nxt.w in ("one", "'s")) or
                    out and out[-1].w in ("to", "from", "at", "till", "until", "for") and (nxt is None or nxt.kind in (
                        "punct", "ent") or nxt.w in ("and", "when", "whenever", "if", "once", "as", "then"))):
                u = Unit(u.w, u.n, "noplace", None, text=f"{u.w} building")  # "when pink calls", "to pink"
            elif colour and (nxt is not None and nxt.w in _LISTED and after is not None and (
                    after.kind == "ent" and after.ent in self.places or after.w in lx.COLOURS) or
                    len(out) > 1 and out[-1].w in _LISTED and (out[-2].kind == "noplace" or out[-2].kind == "ent" and
                                                              out[-2].ent in self.places)):
                u = Unit(u.w, u.n, "noplace", None, text=f"{u.w} building")  # "when pink or green calls"
            if u.kind == "w" and u.w == "off" and out and any(
                    x.kind == "ent" and x.ent in lx.ENTITY_STATE_WORDS for x in out[-4:]) and \
                    out[-1].w in ("goes", "going", "went", "gone", "go"):
                u = Unit("ringing", "ringing")  # "the alarm goes off": it rings
            out.append(u)
        return out

    def _modifies(self, u: Unit, nxt: Unit, after: Unit | None) -> bool:
        """Whether the word after a mention makes it another thing ('phone charger'): a noun
        that ends the phrase (before a verb, a preposition, a marker or the end)."""
        if nxt.kind == "ent":
            return not self.delivery and nxt.ent != u.ent
        if nxt.kind == "w" and nxt.w in ("lid", "lids") and u.ent in self.movables and not self.delivery:
            return True  # "the mug lid": a part of a device is the device, a lid of a mug is not the mug
        if nxt.kind != "w" or not nxt.w.isalpha() or nxt.w in _PART_NOUNS or nxt.w in _NOT_NOUNS:
            return False
        if self.delivery:  # "the white van": no building
            return u.ent in self.places and nxt.w in lx.SERVICE_NOUNS - {"pickup", "picked", "pick", "collected",
                                                                         "fetched", "collecting", "collection"}
        if after is not None and after.kind == "w" and not (after.w in lx.PUNCT or after.w in _PHRASE_END):
            # "the book club flyer": two nouns after the thing name a third thing
            return (self._noun(after) or after.w in _NOUNS or after.n in _NOUNS) and \
                (nxt.w in _NOUNS or nxt.n in _NOUNS or self._noun(nxt))
        if nxt.w.endswith("s") and not nxt.w.endswith("ss") and after is not None and \
                not (after.w in lx.PUNCT or after.w in lx.COPULAS):
            return False  # "the microwave tends to ...": a verb
        if nxt.w in _NOUNS or nxt.n in _NOUNS:  # "the phone case", "the radio station"
            return True
        if (nxt.w in self.known or nxt.n in self.known or nxt.w.endswith(("ing", "ed", "ly"))):
            return False
        return not any(s in self.known for s in stems(nxt.w))

    def _noun(self, x: Unit) -> bool:
        """Whether a word is a noun this world does not know (not a word of its sentences)."""
        return x.kind == "w" and x.w.isalpha() and x.w not in _NOT_NOUNS and x.w not in _PART_NOUNS and \
            x.w not in self.known and x.n not in self.known and not x.w.endswith(("ing", "ed", "ly")) and \
            not any(s in self.known for s in stems(x.w))

    def _vague(self, units: list[Unit]) -> list[Unit]:
        """'something to read lying around' -> one mention, grounded later by the encoder."""
        out: list[Unit] = []
        i = 0
        while i < len(units):
            u = units[i]
            nxt = units[i + 1].w if i + 1 < len(units) else ""
            if u.kind == "w" and u.w in ("something", "anything", "thing", "object") \
                    and nxt in ("to", "for", "you", "that", "which", "used", "meant", "people", "we", "i"):
                j = i + 1
                while j < len(units) and units[j].kind in ("w", "pron") and units[j].w not in _VAGUE_STOP:
                    if units[j].w in lx.TO_PREPS | lx.AT_PREPS and j + 2 < len(units) and \
                            any(x.kind == "ent" for x in units[j + 1:j + 3]):
                        break
                    j += 1
                phrase = " ".join(x.w for x in units[i:j])
                out.append(Unit("", phrase, "vague", None, text=phrase))
                i = j
                continue
            out.append(u)
            i += 1
        return out

    def _possessives(self, units: list[Unit]) -> list[Unit]:
        out: list[Unit] = []
        for i, u in enumerate(units):
            if u.w == "'s":
                prev = units[i - 1] if i else None
                nxt = units[i + 1] if i + 1 < len(units) else None
                if prev is not None and prev.kind == "ent" and nxt is not None and nxt.kind == "ent" and \
                        not self.delivery and out and out[-1] is prev:
                    out.pop()  # "the telly's remote": the remote
                    continue
                if self.delivery and prev is not None and prev.kind == "ent" and \
                        (nxt is None or nxt.w in ("as", "to", "too", "when", "whenever", "if", ",", ".", "once")):
                    out.append(Unit("'s", "'s", "poss"))  # "and orange's as well": its goods
                    continue
                if prev is not None and prev.kind == "ent" and out and out[-1] is prev and nxt is not None and \
                        self._unknown_noun(nxt):
                    # "the remote's batteries", "the orange building's manager": another thing
                    out[-1] = Unit(prev.w, prev.n, "modified", prev.ent, text=f"{prev.text}'s {nxt.w}")
                    continue
                if prev is not None and prev.kind in ("ent", "pron") and nxt is not None and \
                        (nxt.n in self.cargo_words or nxt.kind == "ent" or nxt.n in lx.PLACE_NOUNS
                         or (self.delivery and nxt.w in _OWNED_CARGO)):
                    out.append(Unit("'s", "'s", "poss"))
                else:
                    out.append(Unit("is", "is"))
                continue
            out.append(u)
        return out

    def _unknown_noun(self, x: Unit) -> bool:
        """A word no list knows (nor its stem), which after a possessive names another thing."""
        if x.kind == "w" and self.delivery and x.w in _SUBPLACES:
            return True  # "the red building's car park"
        return x.kind == "w" and x.w.isalpha() and x.w not in _PART_NOUNS and x.w not in _NOT_NOUNS and \
            x.w not in _OWNED_CARGO and not self.is_known(x.w) and not x.w.endswith("ly")

    def _cargo(self, units: list[Unit]) -> list[Unit]:
        """Goods mentions with their owner: 'its goods', 'purple's parcel', 'the red goods',
        'whatever it has', 'what the red building has'."""
        units = self._whatever(units)
        out: list[Unit] = []
        for i, u in enumerate(units):
            if u.kind == "poss" and len(out) >= 2 and out[-1].kind == "ent" and out[-1].ent in self.vocab.cargo_of \
                    and out[-2].kind == "w" and out[-2].w in lx.ACTION_VERBS and i + 1 < len(units) and \
                    units[i + 1].w in lx.TO_PREPS | lx.AT_PREPS | {"over", "across"}:
                owner = out.pop().ent  # "take red's to blue": red's goods
                out.append(Unit("goods", "goods", "cargo", None, owner, text="goods"))
                continue
            is_cargo = u.kind == "w" and (u.n in self.cargo_words or (
                u.w in _OWNED_CARGO and i and (units[i - 1].kind == "poss" or units[i - 1].w in ("its", "their"))))
            if not is_cargo:
                out.append(u)
                continue
            owner = None
            j = len(out) - 1
            while j >= 0 and out[j].kind == "w" and out[j].w in ("own", "waiting", "new", "latest",
                                                                 "outgoing", "ready"):
                j -= 1
            if j >= 0 and out[j].kind == "poss" and j >= 1 and out[j - 1].kind == "ent" \
                    and out[j - 1].ent in self.vocab.cargo_of:
                owner = out[j - 1].ent
                del out[j - 1:]
            elif j >= 0 and out[j].kind == "ent" and out[j].ent in self.vocab.cargo_of:
                owner = out[j].ent
                del out[j:]
            elif j >= 0 and out[j].kind == "pron" and out[j].w in ("its", "their"):
                owner = REF
                del out[j:]
            elif j >= 0 and out[j].kind == "poss" and j >= 1 and out[j - 1].kind == "pron":
                owner = REF
                del out[j - 1:]
            elif j >= 0 and out[j].w in ("caller", "callers"):
                owner = REF
                del out[j:]
            out.append(Unit(u.w, u.n, "cargo", None, owner, text=u.w))
        # "goods_green" written out, "the goods of green", "goods from the green building"
        for i, u in enumerate(out):
            if u.kind == "cargo" and u.owner is None and i + 1 < len(out) and out[i + 1].kind == "ent" \
                    and out[i + 1].ent in self.vocab.cargo_of:
                u.owner = out[i + 1].ent
                out[i + 1] = Unit("", "", "punct-none")
        return [u for u in out if u.kind != "punct-none"]

    def _whatever(self, units: list[Unit]) -> list[Unit]:
        """'whatever it has', 'what they have', 'everything the red building has got': its goods."""
        out: list[Unit] = []
        i = 0
        while i < len(units):
            u = units[i]
            if u.kind == "w" and u.w in ("whatever", "what", "everything", "anything") and i + 2 < len(units):
                j = i + 1
                while j < len(units) and units[j].kind == "w" and units[j].w in lx.DETERMINERS:
                    j += 1
                who = units[j] if j < len(units) else None
                k = j + 1
                if who is not None and k < len(units) and units[k].w in ("has", "have", "had", "got", "holds"):
                    k += 1 + (k + 1 < len(units) and units[k + 1].w in ("got", "waiting", "ready"))
                    if who.kind == "pron" and who.w in ("it", "they"):
                        out.append(Unit("goods", "goods", "cargo", None, REF, text=u.w))
                        i = k
                        continue
                    if who.kind == "ent" and who.ent in self.vocab.cargo_of:
                        out.append(Unit("goods", "goods", "cargo", None, who.ent, text=u.w))
                        i = k
                        continue
            out.append(u)
            i += 1
        return out

    def same_group(self, a: frozenset[str], b: frozenset[str]) -> bool:
        ga = {self.vocab.group_of(v) for v in a}
        gb = {self.vocab.group_of(v) for v in b}
        return bool(ga & gb)


# Words between the names of a list ("pink or green", "red, pink and blue")
_LISTED = {"or", "and", "&", ",", "/"}


def _sound(word: str) -> str:
    """The consonants of a word by their sound ('phone' and 'fone': fn; 'plate' and 'plait': plt)."""
    w = word.lower()
    for a, b in (("ph", "f"), ("ck", "k"), ("wh", "w"), ("kn", "n"), ("gh", ""), ("qu", "kw"), ("x", "ks"),
                 ("dge", "j"), ("dj", "j"), ("pb", "b")):  # ("fridj": fridge; "cubbard": cupboard)
        w = w.replace(a, b)
    w = "".join("s" if c == "c" and nxt in "eiy" else "k" if c in "cq" else c for c, nxt in zip(w, w[1:] + " "))
    out = ""
    for c in w:
        if c not in "aeiouy" and (not out or out[-1] != c):
            out += c
    return out


def _first_vowel(word: str) -> str:
    return next((c for c in word.lower().replace("ph", "f") if c in "aeiou"), "")


def _timed_label(head: list[Unit]) -> bool:
    """A label before a colon that sets a time or a condition ('6pm', 'At 6', 'Every day', 'If time')."""
    return any(any(ch.isdigit() for ch in x.w) or x.w in lx.COND_MARKERS_FLAT or x.w in ("every", "each", "daily")
               for x in head)


def strip_lead(units: list[Unit]) -> list[Unit]:
    changed = True
    while changed and units:
        changed = False
        while units and units[0].kind == "punct":
            units = units[1:]
            changed = True
        for f in sorted(lx.LEAD_FILLERS, key=len, reverse=True):
            k = len(f)
            if len(units) > k and all(units[j].w == f[j] for j in range(k)):
                units = units[k:]
                changed = True
                break
        # A leading label: "Preheat: if the stove is off, ..."
        colon = next((j for j, x in enumerate(units[:4]) if x.w == ":"), None)
        if colon is not None and not any(x.is_ent or x.kind == "pron" or x.w in lx.NEGATORS or x.w in lx.DANGER
                                         or x.w in lx.NEGATING_VERBS or x.w in lx.JUDGING or x.w in lx.VOID_LABELS
                                         for x in units[:colon]) and not _timed_label(units[:colon]):
            # (not "never: ...", "avoid: ...", "example: ...", "6pm: ...", "If time: ...", "Every day: ...")
            units = units[colon + 1:]
            changed = True
            continue
        # A leading purpose: "To wash dishes, place the plates ..."
        if units and units[0].w == "to" and len(units) > 1 and units[1].kind == "w" and \
                units[1].w not in lx.DETERMINERS:
            cut = next((j for j, u in enumerate(units) if u.w == ","), None)
            if cut is not None:
                units = units[cut + 1:]
                changed = True
    return units


def has_content(units: list[Unit]) -> bool:
    return any(x.is_ent or x.kind == "pron" for x in units)


def starts_action(units: list[Unit]) -> bool:
    x = units[0]
    return x.kind == "w" and (x.w in lx.ACTION_VERBS or x.w in ("never", "not", "do", "make", "ensure"))


def place_after(units: list[Unit], j: int) -> int | None:
    while j < len(units) and units[j].kind == "w" and units[j].w in lx.PREP_SKIP:
        j += 1
    if j < len(units) and units[j].kind in ("ent", "vague"):
        return j
    return None


def listing(items) -> str:
    """A short list of names for a message: the first 12, sorted."""
    items = sorted(items)
    return ", ".join(items[:12]) + (", ..." if len(items) > 12 else "")


def stems(word: str) -> set[str]:
    """The word and its forms without -ing/-ed/-es/-s (and a doubled consonant): 'flipped' -> flip."""
    out = {word}
    for suffix in ("ing", "ed", "es", "s"):
        if word.endswith(suffix) and len(word) > len(suffix) + 2:
            base = word[:-len(suffix)]
            out |= {base, base + "e"}
            if len(base) > 2 and base[-1] == base[-2]:
                out.add(base[:-1])
    return out



_GRAMMAR_WORDS = {"on", "off", "open", "in", "at", "to", "it", "is", "the", "a", "an", "and", "or", "if",
                  "when", "from", "of", "by", "up", "down", "back", "not", "no", "all"}
# Words that are goods only when someone's: "black's load", "its deliveries", "Red's pickups".
_OWNED_CARGO = {"load", "loads", "delivery", "deliveries", "pickup", "pickups", "order", "orders", "collection",
                "collections", "drop", "drops"}
# Words before a thing that pick one of several of it ("the bigger mug", "another plate", "the last
# apple"): this world has one of each.
_PICKING = {"other", "another", "bigger", "smaller", "larger", "biggest", "smallest", "largest", "older", "newer",
            "oldest", "newest", "taller", "shorter", "tallest", "shortest", "heavier", "lighter", "heaviest",
            "lightest", "first", "second", "third", "fourth", "fifth", "last", "spare", "extra", "remaining",
            "leftmost", "rightmost", "nearest", "closest", "farthest", "furthest", "cleaner", "dirtier", "cleanest",
            "dirtiest", "newest", "wider", "narrower", "thicker", "thinner"}
# Words before a thing's name that make it another thing ("the licence plate", "the toilet paper").
_NOT_THIS = {"plate": {"license", "licence", "number", "hot", "name", "door", "home", "registration", "base",
                       "dental", "tectonic", "reg"},
             "paper": {"toilet", "tissue", "wrapping", "baking", "kitchen", "tracing", "sand", "crepe", "rice", "wax",
                       "parchment", "greaseproof", "filter", "blotting", "tin", "news", "rolling", "litmus"},
             "apple": {"crab", "toffee", "candy", "adam's", "pine", "custard", "rose"},
             "book": {"e", "audio", "face", "cheque", "check"},
             "mug": {"shot"},
             "towel": {"sanitary"}}
# What a building has that is not the building ("the red building's car park").
_SUBPLACES = {"car", "parking", "lot", "roof", "garage", "yard", "manager", "owner", "staff", "boss", "office",
              "loading", "dock", "entrance", "gate", "reception", "back", "side", "mailbox", "letterbox",
              "lobby", "basement", "neighbour", "neighbor", "tenant", "tenants", "customer", "customers"}
_PART_NOUNS = {"door", "doors", "lid", "hatch", "unit", "set", "itself", "again", "please", "now", "too"}
_NOUNS = (lx.CARGO_NOUNS | lx.SERVICE_NOUNS | lx.PLACE_NOUNS | {"case", "cover", "charger", "cable", "table", "shelf",
                                                              "screen", "button", "plug", "stand", "holder", "light",
                                                              "lamp", "rack", "rail", "tray", "lid", "mat", "bag",
                                                              "box", "strap", "clip", "juice", "pie", "sauce", "watch",
                                                              "handle"}) \
    - {"one", "place", "spot", "point", "stop", "side", "pickup", "pick", "picked", "collected", "fetched",
       "collecting", "collection", "visit", "service", "delivery"}
_NOT_NOUNS = {"somewhere", "anywhere", "everywhere", "nowhere", "elsewhere", "around", "about", "lately",
              "though", "also", "here", "there", "again", "instead", "anyway", "meanwhile", "then", "still",
              "yet", "already", "together", "alone", "ever", "once", "twice", "often", "soon", "afterwards",
              "somehow", "apparently", "obviously", "clearly", "probably", "definitely", "actually"}
_PHRASE_END = (lx.COPULAS | lx.TO_PREPS | lx.AT_PREPS | {"and", "or", "off", "from", "when", "whenever", "if",
                                                         "once", "out", "of", "should", "must", "needs", "need",
                                                         "has", "have", "goes", "go", "back", "away"})
_VAGUE_STOP = {",", ";", ".", "and", "if", "when", "whenever", "once", "then"}


_REASONS = {"because", "since", "cause", "cos", "coz", "cuz", "bc"}
_REMARK_VERBS = {"is", "are", "was", "were", "has", "have", "keeps", "always", "never", "still"}


def cut_reason(u: list[Unit]) -> list[Unit]:
    """Drop a reason or remark after the order: '... because it is open', '... as it has been
    left on', ', it has been open all day', ', they are dirty' (never one that doubts it: see
    `doubting_remark`)."""
    i = _remark_at(u)
    return u if i is None or doubting_remark(u) else u[:i]


def doubting_remark(u: list[Unit]) -> str | None:
    """The remark after an order that takes it back, puts it off or doubts it (', it's a joke',
    ', it's for tomorrow', ', it's not time yet'; of a delivery, ', it's closed'), or None."""
    i = _remark_at(u)
    if i is not None and any(y.w in ("shutdown", "onfire") for y in u[i + 1:]):
        return " ".join(y.text or y.w for y in u[i + 1:])  # "..., since blue is closed today": against the order
    if i is None or u[i].w in _REASONS:
        return None
    remark = [y for k, y in enumerate(u[i + 1:]) if not (k == 1 and y.w == "never")]  # ", it never stays shut"
    delivery = any(y.kind == "cargo" for y in u[:i])
    if any(y.kind == "w" and (y.w in _REMARK_DOUBTS or y.w in lx.NEGATORS or y.w in lx.DANGER and y.w not in
                              _REMARK_SINCE or delivery and y.w in _REMARK_CLOSED) for y in remark):
        return " ".join(y.text or y.w for y in remark)
    return None


def _remark_at(u: list[Unit]) -> int | None:
    """Where a reason or remark after the order starts."""
    for i in range(1, len(u)):
        x, nxt = u[i], u[i + 1] if i + 1 < len(u) else None
        if x.kind == "w" and x.w in _REASONS:
            return i
        if nxt is None or not (nxt.kind == "pron" or nxt.w in ("that", "this")):
            continue
        after = [y.w for y in u[i + 2:i + 4]]
        if x.w in ("as", ",") and after[:1] and after[0] in _REMARK_VERBS and after[1:2] != ["to"] and any(
                y.kind == "w" and y.w in lx.ACTION_VERBS for y in u[:i]):
            return i  # (not ", it has to be ...", nor "For maintenance, it's good to ...")
    return None


# A remark after an order that takes it back, puts it off or doubts it: not a reason to drop
_REMARK_DOUBTS = {"joke", "joking", "kidding", "mistake", "wrong", "test", "testing", "sure", "unsure", "needed",
                  "necessary", "myself", "cancel", "cancelled", "canceled", "yet", "pointless", "useless", "already",
                  "optional", "suggestion", "drill", "practice", "using", "watching", "reading", "cooking", "use"}
# ... and, of a delivery, one that says its building cannot take it ("..., it's closed")
_REMARK_CLOSED = {"closed", "shut", "gone", "moved", "away", "demolished", "unavailable", "full", "empty", "off"}
# Time words that only say how long a state has lasted (", it has been on for hours")
_REMARK_SINCE = {"awhile", "today", "morning", "afternoon", "evening", "night", "tonight", "hours", "minutes", "all",
                 "day", "ages", "again", "still"}


def _in_order(short: str, name: str) -> bool:
    """Whether the letters of short stand in name in the same order."""
    letters = iter(name)
    return all(ch in letters for ch in short)
