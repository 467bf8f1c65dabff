"""Stage 1, words: polite, indirect and passive forms rewritten as plain imperatives.

This works on the words of a sentence, before mentions are found:

- A polite or indirect wrapper at the start of a clause is dropped ("would you mind switching
  ...", "I'd appreciate it if you ...", "be a dear and ...", "if it's no bother, ...", "could you
  ...?"); a question that was only a polite request ends as a statement.
- A passive is turned round: "the radio is to be switched on whenever it is off" -> "switch the
  radio on whenever it is off"; "goods from white are to be taken to red" -> "take goods from
  white to red"; "its cargo gets dropped off at purple", "the TV got turned off", "Orange's
  goods are to end up at blue" alike.
"""

from __future__ import annotations

from exrap_drive.core import lexicon as lx

# Wrappers, longest first: dropped where a clause starts.
_POLITE = tuple(sorted((tuple(p.split()) for p in (
    "would you mind", "would you be so kind as to", "would you kindly", "would you please", "would you",
    "could you please", "could you possibly", "could you kindly", "could you", "can you please", "can you",
    "will you please", "will you", "any chance you could", "any chance you can", "is there any chance you could",
    "i would appreciate it if you could", "i would appreciate it if you would", "i would appreciate it if you",
    "i would appreciate it if", "i would appreciate if you could", "i would appreciate if you would",
    "i would appreciate if you", "i would really appreciate if you could", "appreciate if you could",
    "be a love and", "be a darling and", "be an angel and", "be a star and", "be a good robot and",
    "i would be grateful if", "i would love it if", "i would like it if",
    "i would love it if you could", "i would love it if you", "i would like it if you could",
    "i would like it if you", "i would be grateful if you could", "i would be grateful if you",
    "it would be great if you could", "it would be great if you", "it would be nice if you could",
    "it would be nice if you", "it would help if you could", "it would help if you",
    "it would be great if", "it would be nice if", "it would be lovely if", "it would help if",
    "do me a favour and", "do me a favor and", "be a dear and", "be so kind as to", "please be so kind as to",
    "would it be possible to", "would it be possible for you to",
    "if it is not too much trouble ,", "if it is not too much trouble", "if it is no trouble ,",
    "if it is no bother ,", "if it is not a bother ,", "if you do not mind ,", "if you would not mind ,",
    "if you get a chance ,", "if you get the chance ,", "if you have a moment ,", "if you can ,",
    "if you could ,", "if possible ,", "when you get a chance ,", "i need you to", "i would like you to",
    "i want you to", "i would ask you to", "you could", "please ,", "please", "kindly",
    "can someone", "could someone", "can somebody", "could somebody", "can anyone", "could anyone",
    "is it possible to", "is it possible for you to", "is it possible for someone to", "would it be ok to",
    "please to", "mum says", "mom says", "dad says", "the boss says", "i was told to",
    "can we make sure", "could we make sure", "can we", "could we", "let us make sure", "let us", "we need to",
    "we should", "we must", "we want to", "i need", "we need", "do not forget to", "do not forget ,",
    "would you be so kind as to", "could you be so kind as to", "be so kind as to",
    "would you be kind enough to", "could you be kind enough to", "be kind enough to", "i guess you could",
    "i guess", "i reckon you could", "i reckon", "reckon you could",
    "maybe you could", "perhaps you could", "you could maybe", "you might", "just",
    "i would be most grateful if you could", "i would be very grateful if you could",
    "i would be really grateful if you could", "i would be so grateful if you could",
    "i would be most grateful if", "i would be very grateful if", "you can to", "you can please", "you please",
)), key=len, reverse=True))
# The short words of the wrappers, which a slip of three or four letters may be ("cna you", "yuo")
POLITE_WORDS = frozenset(w for p in _POLITE for w in p if w.isalpha() and len(w) <= 4) & {
    "can", "you", "will", "just", "need", "want", "mind", "kind", "must", "make", "sure"}
_BOUNDARY = {",", ";", ".", "!", "?", ":", "and", "then"}
# Auxiliaries that open a passive, longest first: "is to be", "should be", "gets", "got".
_PASSIVE = tuple(sorted((tuple(p.split()) for p in (
    "is to be", "are to be", "should be", "ought to be", "must be", "needs to be", "need to be", "has to be",
    "have to be", "will be", "is going to be", "are going to be", "want to be", "wants to be", "get", "gets",
    "got", "are to be properly", "should always be", "must always be", "should get", "should always get",
    "were", "was", "be", "to be",
)), key=len, reverse=True))
# "goods to be taken to black": a passive with no verb of its own, only in an order, after its noun
_NOUN_PASSIVE = ("to", "be")
_WANTING = {"want", "wants", "like", "likes", "need", "needs", "ought", "going", "used", "have", "has", "love", "hate",
            "prefer", "expect", "wish"}
# "it would be lovely if the radio were switched off": a passive only after a polite wrapper
_SUBJUNCTIVE = {("were",), ("was",), ("be",)}
# "X is to end up at Y", "X should go to Y", "X got to Y": a thing arriving, said of the thing.
_ARRIVE = tuple(sorted((tuple(p.split()) for p in (
    "is to end up", "are to end up", "should end up", "must end up", "ought to end up", "needs to end up",
    "is to go", "are to go", "should go", "must go", "ought to go", "needs to go", "need to go",
    "got", "get", "gets", "should get", "must get", "is to get", "are to get", "end up", "ends up",
    "has to end up", "have to end up", "has to go", "have to go", "has to get", "have to get", "needs to get",
    "need to get", "will go", "will end up", "would go", "would end up", "ought to get", "are bound", "is bound",
    "bound", "head", "heads", "should head", "must head", "is headed", "are headed", "went", "ended up",
)), key=len, reverse=True))
_BARE_ARRIVE = {("end", "up"), ("ends", "up"), ("got",), ("get",), ("gets",), ("head",), ("heads",), ("went",),
                ("ended", "up")}
# ... said only before "to": "made it to white", "should make it to white"
_ARRIVE_TO = tuple(sorted((tuple(p.split()) for p in (
    "made it", "make it", "makes it", "should make it", "must make it", "has to make it", "have to make it",
    "needs to make it", "is to make it", "are to make it",
)), key=len, reverse=True))
_IRREGULAR = {"taken": "take", "took": "take", "brought": "bring", "driven": "drive", "drove": "drive",
              "put": "put", "shut": "shut", "set": "set", "left": "leave", "kept": "keep", "got": "get",
              "gotten": "get", "given": "give", "sent": "send", "thrown": "throw", "hung": "hang",
              "made": "make", "stuck": "stick", "done": "do", "carried": "carry", "ferried": "ferry",
              "emptied": "empty", "dried": "dry", "run": "run", "ran": "run", "laid": "lay"}


def base_verb(word: str) -> str | None:
    """'switched' -> 'switch', 'taken' -> 'take', 'dropped' -> 'drop'; None if no verb is known."""
    verbs = _VERBS
    if word in verbs:
        return word
    if word in _IRREGULAR:
        return _IRREGULAR[word]
    cands = []
    for suffix in ("ed", "d", "ing"):
        if word.endswith(suffix) and len(word) > len(suffix) + 2:
            stem = word[:-len(suffix)]
            cands += [stem, stem + "e"]
            if len(stem) > 2 and stem[-1] == stem[-2]:
                cands.append(stem[:-1])
            if stem.endswith("i"):
                cands.append(stem[:-1] + "y")
    return next((c for c in cands if c in verbs), None)


def unwrap(words: list[str], is_name=lambda w: False) -> list[str]:
    """Polite wrappers dropped and passives turned round (see the module's docstring); `is_name`
    tells a word that names a thing of the world (for corrections that name one)."""
    words = _confirmed(_filler_commas(_narrative_time(_interrupting(words))), is_name)
    words = _for_others(words)
    words = [w for w in _leading(_introduced(_corrected(words, is_name), is_name)) if w not in _INTERJECTIONS]
    words = _trailing(_phrases(_stutter(words)))
    words = _if_so(_instead(_left_alone(words), is_name))
    out, polite = _drop_polite(words)
    if polite and out and out[-1] == "?":
        out[-1] = "."
    if len(out) > 2 and out[-2:] == [",", "?"]:
        out[-2:] = ["."]  # "put it in the sink, okay?": a tag, not a question
    if len(out) > 3 and out[-3] == "," and out[-2] in _TAG_WORDS and out[-1] in ("?", ".", "!"):
        out[-3:] = ["."]  # "bring the plate to the table, yes?", "..., right?"
    return _active(out, polite)


# A word that asks only for a nod, after a comma at the end ("..., yes?", "..., right?")
_TAG_WORDS = {"yes", "yeah", "right", "alright", "yep", "ya", "innit", "eh", "no"}
# Words that carry no instruction wherever they stand ("okay um if the stove is open close it
# thanks", "kill the telly pls").
_INTERJECTIONS = {"um", "umm", "uh", "uhh", "erm", "er", "hmm", "hm", "yo", "hey", "hi", "hiya", "pls", "plz", "smh",
                  "plse", "thx", "thanks", "thankyou", "ty", "cheers", "ta", "lol", "btw", "okay", "ok", "oh",
                  "ah", "xx", "x", "mate", "buddy", "pal", "guys", "folks", "bro", "dude", "bruh", "fam", "omg", "ugh",
                  "lmao", "lmfao", "tbh", "ngl"}
# Polite tails before the end of a clause ("turn off the telly whenever you get a chance"): no
# condition, a courtesy.
_TAILS = tuple(sorted((tuple(p.split()) for p in (
    "whenever you get a chance", "when you get a chance", "if you get a chance", "whenever you get the chance",
    "when you get the chance", "if you get the chance", "when you have a moment", "when you have a minute",
    "if you have a moment", "when you can", "whenever you can", "if you can", "if you could", "if possible",
    "at some point", "for me", "thank you", "if you would", "if you do not mind", "if you would not mind",
    "please", "at your earliest convenience", "when you are free", "when you have time", "whenever you have time",
    "when you get a sec", "when you have a sec", "when you get a second", "when you get a moment",
    "there is a good lad", "there is a good girl", "there is a good boy", "no worries", "no rush",
    "if you would be so kind", "sorry", "once you can", "as soon as you can", "soon as you can",
    "as soon as possible", "once you are able", "when you are able", "once you get a chance",
    "once you get the chance", "once you have a moment", "once you have time", "once you are free",
)), key=len, reverse=True))


# Openers that only take the floor ("Hang on, the radio's still on."), before a comma.
_OPENERS = {("hang", "on"), ("hold", "on"), ("wait",), ("look",), ("listen",), ("right",), ("well",), ("alright",),
            ("oh", "and"), ("by", "the", "way"), ("one", "more", "thing"), ("quick", "one"), ("heads", "up"),
            ("reminder",), ("note",), ("please", "note"), ("fyi",), ("also",), ("sorry",), ("so",),
            ("going", "forward"),
            ("from", "now", "on"), ("kindly", "note"), ("remember",), ("listen", "up"), ("listen", "up", "everyone"),
            ("before", "you", "do", "anything", "else"), ("first", "things", "first"), ("quick", "favour"),
            ("no", "rush"), ("no", "hurry"), ("no", "pressure"), ("not", "urgent"), ("not", "important"),
            ("quick", "favor"), ("one", "thing"), ("just", "so", "you", "know")}
# Where the writer is off to, before the comma of a message ("going to bed, can you ...")
_OPENERS |= {tuple(p.split()) for p in (
    "going to bed", "off to bed", "heading to bed", "heading out", "off out", "off to work", "leaving now",
    "popping out", "just leaving", "going out", "i am off", "i am heading out", "i am going to bed", "i am going out",
    "i am off to bed", "i am off to work", "i am leaving now", "i am popping out", "on my way out")}
# Whom a message speaks to, before its first comma ("Sweetie, ...", "Bhaiya, ...", "Team, ...")
_ADDRESSEES = {"sweetie", "sweetheart", "honey", "darling", "love", "hun", "babe", "kiddo", "son", "team", "everyone",
               "all", "sir", "madam", "maam", "boss", "bhai", "bhaiya", "didi", "dude", "bro", "mate", "robot",
               "assistant", "driver", "guys", "folks", "oi", "oy", "kid", "kids"}
_OPENERS |= {(w,) for w in _ADDRESSEES}
# ... after a word of courtesy or greeting ("Please robot, ...", "ok team, ...")
_OPENERS |= {(lead, w) for lead in ("please", "hey", "hi", "hello", "ok", "okay") for w in _ADDRESSEES}
# Whole sentences of courtesy ("I hope this message finds you well."), dropped where they stand.
_PLEASANTRIES = tuple(tuple(p.split()) for p in (
    "i hope this message finds you well", "i hope this email finds you well", "i hope this finds you well",
    "hope this finds you well", "hope you are well", "i hope you are well", "hope you are doing well",
    "i hope you are doing well", "hope all is well", "i hope all is well"))
# "(so) a couple of things, ...", "two jobs: ...": a count of what follows
_OPENERS |= {(*so, *a, n, *of, t) for so in ((), ("so",)) for a in ((), ("a",)) for n in (
    "couple", "few", "two", "three", "four", "some") for of in ((), ("of",)) for t in (
    "things", "jobs", "tasks", "requests", "rules", "instructions", "orders")
    if not (a and n in ("two", "three", "four", "some"))}


# Words after a sign-off's first word that make it no sign-off ("Thanks, and close the fridge.")
_NOT_SIGNED = {"and", "also", "too", "then", "if", "when", "whenever", "but", "please", "pls"}
# First words of a sign-off ("Kind regards, M.", "Many thanks, Priya", "With thanks", "Thx, Dad")
_SIGN_OFFS = {"regards", "best", "cheers", "thanks", "ta", "sincerely", "love", "kind", "many", "warm", "warmest",
              "yours", "respectfully", "with", "thx", "thnx", "tx", "ty", "tnx", "xoxo"}
# A last sentence that only closes the message ("That's all, thanks!", "Got it?")
_LAST_WORDS = tuple(tuple(p.split()) for p in (
    "that is all", "that is it", "that will be all", "that is everything", "got it", "that is all for now",
    "thank you", "thank you so much", "thanks a lot", "much appreciated", "you are a star", "you are the best",
    "over", "over and out", "out", "roger", "copy that", "ten four", "that is an order",  # a radio's sign-off
    "nite", "night night", "good night", "goodnight", "nighty night", "sorry", "sorry about that",
    "going to sleep", "off to sleep", "going to bed", "off to bed", "i am going to bed", "i am off to bed",
    "i am going to sleep", "i am going to lie down", "going to lie down", "going to crash", "bye", "bye now",
    "see you", "see you later", "ttyl", "much obliged", "thank you kindly", "now", "right now",
    "so do that", "do that", "just do that", "do that please", "so do that please", "please do that",
    "now please", "please", "asap", "quickly", "quick", "talk later", "anyway talk later", "speak later",
    "anyway speak later", "talk soon", "speak soon", "catch you later", "gotta run", "got to run", "must dash",
    "gotta dash", "i have got to run", "long story", "long story short", "do not ask", "dont ask",
    "thank you very much", "thanks very much", "thanks so much", "many thanks", "thank you kindly dear",
    "thank you dear", "bye bye", "thanks bye", "thank you bye", "ok bye", "okay bye"))
_ADDRESSED = {"sir", "madam", "maam", "mate", "boss", "dear", "love", "buddy", "pal", "team", "all", "everyone",
              "robot", "x", "xx", "xxx"}  # "Thank you sir.", "Thanks mate."


def _for_others(words: list[str]) -> list[str]:
    """'Kids, turn off the tv. Robot, close the fridge.': a message whose sentences speak to the
    robot and to someone else, each by name before a comma or a colon; marked so that it is refused
    (which orders are the robot's?)."""
    heads: list[tuple[str, ...]] = []
    start = 0
    for k in range(len(words) + 1):
        if k == len(words) or words[k] in (".", "!", "?", ";"):
            sent = words[start:k]
            c = next((j for j, w in enumerate(sent[:4]) if w in (",", ":")), None)
            if c:
                heads.append(tuple(w for w in sent[:c] if w not in ("hey", "hi", "ok", "okay", "and", "oh")))
            start = k + 1
    robot = any(h and all(w in _ROBOT_NAMES for w in h) for h in heads)
    other = any(h and h[-1] in _OTHER_PEOPLE for h in heads)
    alone = not robot and any(len(h) == 1 and h[0] in _PEOPLE_ONLY for h in heads)  # "Kids, turn off the tv!"
    return ["othersorder"] + words if robot and other or alone else words


_ROBOT_NAMES = {"robot", "assistant", "you", "u", "bot", "driver", "van"}
_OTHER_PEOPLE = {"kids", "kid", "children", "son", "daughter", "dad", "daddy", "mum", "mom", "mummy", "mommy", "me",
                 "husband", "wife", "grandma", "grandpa", "honey", "sweetie", "darling", "love", "babe", "drivers",
                 "others", "everyone", "team", "guys", "folks", "tom", "sam", "jack", "anna", "ben", "lucy", "dave"}
# ... who are never the robot, even when a message speaks to no one else
_PEOPLE_ONLY = {"kids", "kid", "children", "daughter", "dad", "daddy", "mum", "mom", "mummy", "mommy", "husband",
                "wife", "grandma", "grandpa", "tom", "sam", "jack", "anna", "ben", "lucy", "dave"}


def _introduced(words: list[str], is_name) -> list[str]:
    """'This is grandma, could you ...', "Hi, it's me.": the writer saying who writes, where a
    clause starts, dropped with its comma or full stop."""
    out: list[str] = []
    i = 0
    while i < len(words):
        if not out or out[-1] in _BOUNDARY or out[-1] in _INTERJECTIONS or out[-1] in ("hello", "hi", "hey"):
            j = i + 2
            if words[i:j] in (["this", "is"], ["it", "is"], ["it", "'s"]):
                j += words[j:j + 1] in (["your"], ["my"], ["the"], ["ur"])
                k = j
                while k < len(words) and k < j + 2 and words[k] in _WRITERS and not is_name(words[k]):
                    k += 1
                k += words[k:k + 1] == ["here"]
                if k > j and k < len(words) - 1 and words[k] in (",", ".", "!"):
                    i = k + 1
                    continue
            if words[i:i + 1] and words[i] in _WRITERS and words[i + 1:i + 2] == ["here"] and \
                    words[i + 2:i + 3] in ([","], ["."], ["!"]) and i + 3 < len(words):
                i += 3  # "Hi, dispatch here. ...", "mum here, ..."
                continue
        out.append(words[i])
        i += 1
    return out


# Who writes, in "this is ...", "it's ... here"
_WRITERS = {"me", "grandma", "grandpa", "granny", "gran", "nan", "nana", "nanna", "grandad", "granddad", "mum", "mom",
            "mummy", "mommy", "mama", "dad", "daddy", "papa", "auntie", "aunt", "uncle", "owner", "landlord",
            "landlady", "neighbour", "neighbor", "flatmate", "roommate", "housemate", "husband", "wife", "son",
            "daughter", "boss", "manager", "dispatch", "dispatcher", "office", "hq", "base", "control"}


def _leading(words: list[str]) -> list[str]:
    """Openers dropped where a clause starts, before their comma."""
    out: list[str] = []
    i = 0
    greeting = 1 + (words[:1] == ["good"])  # "Morning!", "Good evening, ..."
    if words[greeting - 1:greeting] in (["morning"], ["afternoon"], ["evening"]) and len(words) > greeting + 2 and \
            words[greeting] in _ADDRESSEES and words[greeting + 1] in ("!", ",", "."):
        words = words[greeting + 2:]  # "Morning driver! ...", "Evening all, ..."
    if words[greeting - 1:greeting] in (["morning"], ["afternoon"], ["evening"]) and len(words) > greeting + 1 and \
            words[greeting] in ("!", ",", ".") and (greeting == 2 or words[greeting] == "!"):
        words = words[greeting + 1:]
    if words[:1] in (["dear"], ["hi"], ["hello"], ["hey"]):  # "Dear assistant, ...", "Hi team, ..."
        c = next((k for k in range(1, min(4, len(words))) if words[k] == ","), None)
        if c is not None and c + 1 < len(words):
            i = c + 1
    for k in range(len(words) - 1, i, -1):  # "... Regards, M.", "... Thanks, Sam", "... That's all!": a sign-off
        if words[k - 1] in (".", "!", "?") and (words[k] in _SIGN_OFFS and len(words) - k <= 12 and not any(
                w in lx.ACTION_VERBS or w in _NOT_SIGNED for w in words[k + 1:]) or any(
                tuple(words[k:k + len(p)]) == p and all(w in lx.PUNCT or w in _INTERJECTIONS or w in _ADDRESSED
                                                        for w in words[k + len(p):]) for p in _LAST_WORDS)):
            words = words[:k]  # (not "..., best to close it"); "That's it. Going to sleep.": each, last first
    if len(words) > 3 and words[-1] in _WRITERS and words[-2] == "," and words[-3] in (".", "!", "?"):
        words = words[:-2]  # "... shut it. - Dad": who writes, after a dash
    while i < len(words):
        if not out or out[-1] in _BOUNDARY:
            nice = next((p for p in _PLEASANTRIES if tuple(words[i:i + len(p)]) == p and i + len(p) < len(words)
                         and words[i + len(p)] in (".", "!", ",")), None)
            if nice:
                i += len(nice) + 1
                continue
            j = i
            while j < len(words) and words[j] in _INTERJECTIONS:  # "hey so, ..."
                j += 1
            if not out and words[j:j + 2] == ["actually", ","] and j + 2 < len(words):
                i = j + 2  # "Actually, turn off the radio.": nothing before it to take back
                continue
            hit = next((p for p in _OPENERS if tuple(words[j:j + len(p)]) == p and j + len(p) < len(words)
                        and (words[j + len(p)] in (",", ":", "!") or words[j + len(p)] == "." and
                             j + len(p) + 1 < len(words) and p[0] not in _ADDRESSEES)), None)  # "Quick one. ..."

            if hit:
                i = j + len(hit) + 1
                continue
        out.append(words[i])
        i += 1
    return out


# Words that take back what was just said, and whether they may stand without a comma before
# them ("turn on the radio no wait the tv"; a bare "actually" or "sorry" needs one).
_CORRECTIONS = tuple(sorted(((tuple(p.split()), free) for p, free in (
    ("no hang on", True), ("no , hang on", True), ("no hold on", True), ("no wait", True), ("no , wait", True),
    ("wait no", True), ("wait , no", True), ("actually no", True), ("actually", False), ("i mean", False),
    ("or actually", False), ("or , actually", False), ("or , actually ,", False), ("or wait", False),
    ("i meant", True), ("sorry", False), ("or rather", True), ("no sorry", True), ("no , sorry", True),
    ("sorry , i meant", True), ("sorry i meant", True), ("sorry , i mean", True), ("sorry i mean", True),
    ("no ,", False), ("oops", False), ("my bad", False), ("scratch that", False), ("correction", False),
    ("make that", False), ("hang on", False), ("hold on", False), ("or better", False), ("or better yet", False),
    ("or even better", False),
)), key=lambda h: len(h[0]), reverse=True))
# Markers that take back the whole order before them when a new order follows
_RETRACTING = {("no", "wait"), ("no", ",", "wait"), ("actually", "no"), ("no", "sorry"), ("no", ",", "sorry"),
               ("i", "meant"), ("sorry", ",", "i", "meant"), ("sorry", "i", "meant"), ("scratch", "that"),
               ("wait", "no"), ("wait", ",", "no"), ("sorry", ",", "i", "mean"), ("sorry", "i", "mean")}
# Words that make a correction more than a replacement ("Sorry, I meant when white calls too.")
_NOT_PLAIN = {"too", "also", "well", "first", "then", "or", "and", "but", "stops", "stop", "stopped", "stopping",
              "only", "again", "before", "after", "until", "till", "unless", "except", "instead", "either", "both",
              "every", "each", "next", "last", "on", "at", "by", "via"}
_TAKES_BACK = {p.split()[0] for p in lx.TAKE_BACK} | {"leave", "drop", "ignore", "disregard"}
_SAME_GOODS = {"it", "them", "its", "their", "the", "goods", "stuff", "things", "parcels", "cargo", "freight"}
_RESTART = {"i", "mean", "meant", ",", "no"}  # "sorry, I meant ...", "actually no, ...": more of the marker
_ARTICLES = {"the", "a", "an", "my", "your", "our"}
_PARTICLES = {"on", "off", "up", "down", "back", "away", "out", "over"}
_NOT_A_PHRASE = {"could", "can", "would", "will", "please", "you", "if", "when", "whenever", "is", "are", "it"}


# Words a speaker says twice when starting over ("when, when yellow calls", "could you, could you")
_STUTTERED = {"when", "whenever", "if", "could", "can", "would", "will", "you", "i", "we", "the", "to", "a", "and",
              "so", "please", "take", "bring", "put", "its", "their", "my"}
_YES = {"yeah", "yes", "yep", "yup", "right", "exactly", "correct", "that", "is", "it", "the", "one", "building", ","}


def _confirmed(words: list[str], is_name) -> list[str]:
    """'... to, uh, purple. Purple, yeah.': a last sentence that only says again a name said
    before is dropped; 'Both red and green: ...': a leading 'both' of a list goes."""
    if words[:1] == ["both"] and len(words) > 3 and is_name(words[1]) and "and" in words[2:4]:
        words = words[1:]
    for k in range(len(words) - 3):  # "... to white. Wait, not white. Green.": the name it takes back
        if words[k] != "not" or (k and words[k - 1] not in (".", "!", ",", "wait", "no", "sorry")):
            continue
        if not (is_name(words[k + 1]) and words[k + 2] in (".", "!", ",") and is_name(words[k + 3])) or \
                k + 4 < len(words) and words[k + 4] not in (".", "!", ","):
            continue  # ("wait, not blue, purple is closed": no correction)
        old, new = words[k + 1], words[k + 3]
        s0 = k
        while s0 > 0 and words[s0 - 1] in ("wait", "no", "sorry", ","):
            s0 -= 1
        before = words[:s0]
        e = k + 4
        if old in before:
            at = len(before) - 1 - before[::-1].index(old)
            before = before[:at] + [new] + before[at + 1:]
        elif new not in before:
            continue
        return _confirmed(before + words[e:], is_name)
    ends = [k for k, w in enumerate(words[:-1]) if w in (".", "!", "?")]
    if ends:
        last = [w for w in words[ends[-1] + 1:] if w not in lx.PUNCT]
        names = [w for w in last if w not in _YES]
        said = words[ends[-2] + 1 if len(ends) > 1 else 0:ends[-1]]  # the sentence just before it (not "on the
        if names and len(last) <= 4 and all(is_name(w) and w in said for w in names):  # bed. No, the desk. Bed.")
            return words[:ends[-1] + 1]
    return words


def _interrupting(words: list[str]) -> list[str]:
    """'Deliveries from the blue building, once it calls, get dropped at white.': a condition set
    off by commas between a subject and its verb goes after the sentence ('... get dropped at
    white, once it calls')."""
    out: list[str] = []
    start = 0
    for end in [k for k, w in enumerate(words) if w in (".", "!", "?", ";")] + [len(words)]:
        s = words[start:end]
        commas = [k for k, w in enumerate(s) if w == ","]
        alone = len(commas) == 2 and "and" not in s[commas[1]:]  # (no more after it for the condition to reach)
        if alone and commas[0] >= 2 and s[commas[0] + 1] in _MARKER_WORDS and \
                s[0] not in lx.ACTION_VERBS and s[0] not in _MARKER_WORDS and \
                not any(w in _MARKER_WORDS or w in lx.ACTION_VERBS and not (j and s[j - 1] in _OWNERS)
                        for j, w in enumerate(s[:commas[0]])) and \
                commas[1] + 1 < len(s) and s[commas[1] + 1] in _PREDICATE_STARTS:  # ("red's stuff": a noun)
            a, b = commas[0], commas[1]
            s = s[:a] + s[b + 1:] + [","] + s[a + 1:b]
        elif alone and commas[0] >= 2 and s[commas[0] + 1] in ("if", "when", "whenever", "once") and \
                (s[0] in lx.ACTION_VERBS or s[0] in ("please", "kindly") and s[1] in lx.ACTION_VERBS) and \
                not any(w in _MARKER_WORDS for w in s[:commas[0]]) and commas[1] + 1 < len(s) and \
                s[commas[1] + 1] in lx.TO_PREPS | lx.AT_PREPS | {"back", "its", "their"}:
            a, b = commas[0], commas[1]  # "put the book, if it's on the desk, on the bed"
            s = s[:a] + s[b + 1:] + [","] + s[a + 1:b]
        out += s + words[end:end + 1]
        start = end + 1
    return out


_OWNERS = {"'s", "the", "its", "their"}
_ASKING = {"could", "can", "would", "will", "you", "u", "please", "kindly", "pls"}  # before an order asked for
_MARKER_WORDS = {"when", "whenever", "once", "if", "as", "after", "every", "each", "any"}
# Words a subject's verb phrase begins with ("... get dropped at white", "... should go to red")
_PREDICATE_STARTS = {"get", "gets", "go", "goes", "should", "must", "need", "needs", "are", "is", "have", "has",
                     "will", "ought", "want", "wants", "can"}


def _narrative_time(words: list[str]) -> list[str]:
    """'I left the closet open this morning, could you shut it?': a time at the end of what a
    person did (a person, then a verb in the past) tells when it happened, not when to act, and
    goes."""
    out = list(words)
    k = 0
    while k < len(out):
        n = next((len(t) for t in _PAST_TIMES if tuple(out[k:k + len(t)]) == t), 0)
        end = k + n
        if not n or end < len(out) and out[end] not in (",", ".", "!", ";", "and"):
            k += 1
            continue
        start = max((j + 1 for j in range(k) if out[j] in (",", ".", "!", "?", ";")), default=0)
        did = next((j for j in range(start, k) if out[j] in lx.PEOPLE and any(
            w in _PAST_DID or w.endswith("ed") and len(w) > 3 and w not in _PAST_SAID
            for w in out[j + 1:min(j + 4, k)])), None)
        if did is not None and any(w in ("to", "goes", "go", "should", "will", "must", "would") or w in _PAST_SAID
                                   for w in out[did + 1:k]):
            did = None  # "I asked you to turn on the tv this evening", "we agreed the tv goes off this evening"
        if did is not None and out[did] in ("you", "u") and start == 0 and all(w in lx.PUNCT for w in out[end:]):
            did = None  # "You put the book on the sofa yesterday.": all the message says, of the robot's own doing
        if did is not None:
            del out[k:end]
        else:
            k += 1
    return out


_PAST_TIMES = tuple(sorted((tuple(p.split()) for p in (
    "this morning", "last night", "yesterday", "earlier", "earlier today", "this afternoon", "this evening",
    "earlier on", "last week", "yesterday evening", "yesterday morning", "the other day", "again today",
    "before i left", "on my way out", "when i left", "when i went out")), key=len, reverse=True))
_PAST_SAID = {"agreed", "asked", "told", "said", "promised", "planned", "decided", "wanted", "needed", "arranged",
              "scheduled", "booked", "requested", "ordered", "meant", "hoped", "expected"}
_PAST_DID = {"left", "forgot", "put", "kept", "got", "took", "threw", "was", "were", "fell", "went", "came", "had",
             "did", "saw", "found", "dropped"}


def _filler_commas(words: list[str]) -> list[str]:
    """'to, um, green', 'if the fridge is... um... open': the commas around a filler, and the
    trailing dots of a pause, after a word that cannot end a phrase (a preposition, a determiner,
    a copula) go."""
    out: list[str] = []
    for k, w in enumerate(words):
        real = next((x for x in reversed(out) if x not in _INTERJECTIONS and x != "."), None)
        pause = w == "." and (k + 1 < len(words) and words[k + 1] == "." or k and words[k - 1] == ".")
        if pause and real in lx.DETERMINERS | _UNFINISHED or w == "," and real in lx.TO_PREPS | lx.AT_PREPS | \
                lx.DETERMINERS | _UNFINISHED and (k + 1 < len(words) and words[k + 1] in _INTERJECTIONS or
                                                  k and words[k - 1] in _INTERJECTIONS):
            continue
        out.append(w)
    return out


# Words after which a pause ("is... um... open") leaves the phrase unfinished.
_UNFINISHED = {"is", "are", "was", "were", "be", "the", "a", "an", "its", "their", "his", "her", "my", "to", "in",
               "into", "onto", "at"}


def _stutter(words: list[str]) -> list[str]:
    """'when, when yellow calls', 'could you, could you ...': a phrase said twice is said once."""
    out: list[str] = []
    for w in words:
        out.append(w)
        for n in (3, 2, 1):
            gap = 0  # the comma, or the dots of a pause ("if yellow... if yellow calls"), between the two
            while len(out) > n + gap and out[-n - gap - 1] in (",", "."):
                gap += 1
            if gap and (gap == 1 or "," not in out[-n - gap:-n]) and len(out) >= 2 * n + gap and \
                    out[-2 * n - gap:-n - gap] == out[-n:] and out[-n] in _STUTTERED | _MARKER_WORDS and \
                    all(x.isalpha() for x in out[-n:]) and (out[-n - 1] == "," or gap > 1 or n > 1):
                del out[-n - gap:]
                break
    return out


def _corrected(words: list[str], is_name=lambda w: False) -> list[str]:
    """What is taken back, replaced by what follows: 'to the green building, no wait, to black'
    -> 'to black'; '... to black... actually no, make that red' -> '... to red'; 'turn on the
    radio no wait the tv' -> 'turn on the tv' (the last phrase before the marker, from its
    determiner); 'take the goods to blue no wait green' -> '... to green'."""
    words = _appositive(_mean_after(words), is_name)
    for _ in range(3):
        fixed = _instead_last(words, is_name) or _correct_once(words, is_name)
        if fixed is None:
            return words
        words = fixed
    return words


def _mean_after(words: list[str]) -> list[str]:
    """'Close the fridge, the closet I mean.' -> 'Close the fridge, I mean the closet.': a
    correction whose 'I mean' comes after what it puts in."""
    for k in range(1, len(words) - 2):
        if words[k] != "," or words[k + 1] not in _ARTICLES:
            continue
        j = next((j for j in range(k + 2, min(len(words), k + 7)) if words[j:j + 2] in (["i", "mean"],
                                                                                         ["i", "meant"])), None)
        if j is None or any(w in lx.PUNCT for w in words[k + 1:j]) or \
                j + 2 < len(words) and words[j + 2] not in lx.PUNCT:
            continue
        return words[:k + 1] + words[j:j + 2] + words[k + 1:j] + words[j + 2:]
    return words


def _appositive(words: list[str], is_name) -> list[str]:
    """'... to blue, the green one.': a second building said beside the destination with no word
    of correction: a slip, or a second place? Marked so that it is refused."""
    for k in range(2, len(words) - 2):
        n = k - 1 - (words[k - 1] in ("one", "building") and k > 2)  # "to the blue one, the green one"
        if words[k] not in (",", "-", "the") or not is_name(words[n]) or words[n] in _ARTICLES or \
                words[n - 1 - (words[n - 1] == "the" and n > 1)] not in lx.TO_PREPS | _MARKER_WORDS - {"as", "any"}:
            continue
        j = k + (words[k] != "the")  # ("to blue (the white one)": the brackets are gone)
        while j < len(words) and words[j] in ("you", "know", ",", "i", "think", "like"):
            j += 1  # "to blue, you know, the white one"
        if words[j:j + 1] != ["the"] or j + 1 >= len(words) or not is_name(words[j + 1]) or \
                words[j + 1] == words[n]:
            continue
        tail = words[j + 2:j + 3]
        if tail in (["one"], ["building"]) and (j + 3 == len(words) or words[j + 3] in lx.PUNCT | {")"}) or \
                not tail or tail[0] in lx.PUNCT or tail[0] == ")":
            return words[:k + 1] + ["besidename"] + words[k + 1:]
    return words


def _instead_last(words: list[str], is_name) -> list[str] | None:
    """'... to blue. (Actually,) take them to purple instead.': a later sentence that ends in
    'instead' read as a correction of the one before; None where it corrects nothing (and its
    'instead' is left to be refused)."""
    for e in range(2, len(words)):
        if words[e - 1] != "instead" or words[e] not in (".", "!") and e != len(words) - 1 or \
                words[e - 2] in lx.PUNCT:
            continue
        e = e if words[e] in (".", "!") else len(words)
        s = max((b + 1 for b in range(e - 1) if words[b] in (".", "!", "?", ";")), default=0)
        if not s or words[s - 1] == ";":
            return None  # ("do not deliver to green; deliver to black instead": the one turned down, said)
        s0 = max((b + 1 for b in range(s - 1) if words[b] in (".", "!", "?", ";")), default=0)
        if any(w in lx.NEGATORS or w in ("do", "dont") and words[b + 1:b + 2] == ["not"]
               for b, w in enumerate(words[s0:s], s0)):
            return None  # ("Don't take it to blue. Take it to green instead.": not a correction of the one before)
        body = words[s:e - 1]
        marked = next((p for p, _ in _CORRECTIONS if tuple(body[:len(p)]) == p), None)
        said = body if marked else ["actually", ","] + body
        trial = words[:s] + said + words[e:]
        fixed = _correct_once(trial, is_name)
        if fixed is not None and fixed.count(said[0]) < trial.count(said[0]):
            return fixed
        return None
    return None


def _correct_once(words: list[str], is_name) -> list[str] | None:
    for m in range(2, len(words)):
        hit = next((p for p, free in _CORRECTIONS if tuple(words[m:m + len(p)]) == p and (
            free or words[m - 1] in (",", ".", "!", "?", ";"))), None)
        if hit is None:
            continue
        after = m + len(hit)
        while after < len(words) and words[after] in _RESTART:
            after += 1
        if words[after:after + 2] in (["hang", "on"], ["hold", "on"]):  # "no, hang on, to purple"
            after += 2
            while after < len(words) and words[after] in _RESTART:
                after += 1
        if words[after:after + 1] in (["it"], ["that"], ["they"]) and words[after + 1:after + 2] in (
                ["is"], ["'s"], ["are"]):  # "no hang on, it's clean, put it in the cupboard": the reason between
            comma = next((j for j in range(after + 2, min(len(words), after + 6)) if words[j] == ","), None)
            if comma is not None and words[comma + 1:comma + 2] and words[comma + 1] in lx.ACTION_VERBS:
                after = comma + 1
        end = m  # where the taken-back words end ("to black... actually no, ...")
        while end > 0 and words[end - 1] in (",", ".", "!", "?", ";", "wait", "hmm", "oh"):
            end -= 1
        start = max((j + 1 for j in range(end) if words[j] in (",", ";", ".", "!", "?", "and", "then")), default=0)
        if after < len(words) and words[after] == "not":  # "wait, no, not the sink, the dishwasher"
            comma = next((j for j in range(after + 1, min(len(words), after + 6)) if words[j] == ","), None)
            said = [w for w in words[after + 1:comma or after] if w not in _ARTICLES]
            if comma is None or not said or not all(w in words[start:end] for w in said):
                continue  # (the sink of another clause, or of none)
            after = comma + 1
        rest = words[after:]
        if not rest or end <= start or rest[0] in _TAKES_BACK or rest[0] == "for":
            continue  # ("Actually scratch the closet, ...": an order taken back by name, not a new phrase)
        stop0 = next((j for j in range(len(rest)) if rest[j] in lx.CLAUSE_END), len(rest))
        if any(w in ("too", "also") or w == "well" and j and rest[j - 1] == "as" for j, w in enumerate(rest[:stop0])):
            continue  # "Make that the cabinet too.": one more, not a replacement
        if rest[0] not in ("when", "whenever", "if", "once") and any(w in _CALLS - {"when", "if", "whenever"}
                                                                     for w in rest[:stop0]) and \
                not any(w in lx.COND_MARKERS_FLAT for w in words[start:end]):
            return words[:m] + ["unclearfix"] + rest  # "Make that green calls.": the caller, or the destination?
        if rest[:2] in (["make", "that"], ["make", "it"]):
            rest = rest[2:]
        if not rest:
            continue
        to = max((j for j in range(start, end) if words[j] in lx.TO_PREPS | lx.AT_PREPS), default=None)
        det = max((j for j in range(start, end) if words[j] in _ARTICLES), default=None)
        stop = next((j for j in range(len(rest)) if rest[j] in lx.CLAUSE_END), len(rest))
        plain = not any((w in _NOT_PLAIN and not (w == "on" and (rest[j] in lx.COPULAS or rest[j + 2:j + 3] in (
            ["the"], ["my"], ["your"], ["our"])) or w == "instead" and j + 2 == stop)) or w in lx.DANGER or
            w in lx.NEGATORS or w.isdigit() for j, w in enumerate(rest[1:stop]))  # ("... is on": a state; "on the
        # shelf": a place; "... instead" at the end: the replacement said again)
        while start + 1 < end and words[start] in _ASKING:  # "Could you put the towel in ...? Actually no, ..."
            start += 1
        s0 = max((j + 1 for j in range(end) if words[j] in (".", "!", "?", ";")), default=0)
        if rest[0] in lx.ACTION_VERBS and to is not None and plain and "them" in rest[1:stop] and \
                sum(w in lx.TO_PREPS | lx.AT_PREPS for w in words[s0:end]) > 1:
            return words[:m] + ["unclearpick"] + rest  # "... the mug in the sink and the plate in the cabinet. ..., put
            # them in the dishwasher": both, or the last?
        if rest[0] in lx.ACTION_VERBS and to is not None and plain:  # "... to blue. Sorry, I meant deliver to black."
            prep = next((j for j in range(1, min(stop, 4)) if rest[j] in lx.TO_PREPS | lx.AT_PREPS), None)
            if prep is not None and 0 < stop - prep - 1 <= 3 and all(
                    w in _SAME_GOODS or w == "back" and k for k, w in enumerate(rest[1:prep])) and \
                    not any(w in lx.ACTION_VERBS or w in _NOT_A_PHRASE or w in lx.COND_MARKERS_FLAT
                            for w in rest[prep + 1:stop]):
                j = to + 1  # the destination taken back ends after its name ("to red when black calls")
                while j < end and words[j] in lx.DETERMINERS:
                    j += 1
                j += 1 + (j + 1 < end and words[j + 1] in ("building", "one", "place"))
                return words[:to] + rest[prep:stop] + words[j:end] + rest[stop:]
        if hit in _RETRACTING and rest[0] in lx.ACTION_VERBS and plain and start < end and \
                words[start] in lx.ACTION_VERBS and not any(w in lx.COND_MARKERS_FLAT for w in words[start:end]):
            return words[:start] + rest  # "close the fridge, wait no, close the closet": the order anew
        if rest[0] in ("when", "whenever", "if", "once") and plain and \
                words[end:end + 1] in ([","], ["."], ["!"], [";"]) and 0 < stop <= 6 and \
                not any(w in lx.ACTION_VERBS or w in lx.TO_PREPS for w in rest[1:stop]):
            c = max((j for j in range(s0, end) if words[j] == rest[0] or words[j] in ("when", "whenever", "if",
                                                                                        "once")), default=None)
            if c is not None:  # "When purple calls, take ... Sorry, I meant when white calls.": the condition anew
                comma = next((j for j in range(c + 1, end) if words[j] == ","), end)
                return words[:c] + rest[:stop] + words[comma:end] + words[end:end + 1] + rest[stop + 1:]
        said = _said_with(words, to, end) if to is not None else []  # "to white when green calls - ..."
        if rest[0] in lx.TO_PREPS | lx.AT_PREPS and to is not None:
            if said and any(w in _CALLS for w in rest[:stop]):
                return words[:m] + ["unclearfix"] + rest
            if said:
                k = next((j for j in range(1, len(rest)) if rest[j] in lx.PUNCT), len(rest))
                return words[:to] + rest[:k] + said + _not_again(rest[k:], words[to + 1:end - len(said)])
            return words[:to] + rest
        if rest[0] == words[start] and rest[0] in lx.COND_MARKERS_FLAT:
            return words[:start] + rest  # "When red, sorry, I mean when yellow calls, ...": said again
        phrase = next((rest[:j] for j in range(len(rest)) if rest[j] in lx.PUNCT or rest[j] == "and"), rest)
        if not 0 < len(phrase) <= 4 or any(w in lx.ACTION_VERBS or w in _NOT_A_PHRASE for w in phrase):
            continue  # "Close it. Sorry, could you also ...": a new sentence, not a correction
        if to is not None and to < end - 1 and rest[0] in _ARTICLES and len(phrase) > 1 and is_name(phrase[1]) and \
                is_name(words[end - 1]):  # "to blue, I mean the green one": a building named with its article
            phrase, rest = phrase[1:], rest[1:]
        if to is not None and to < end - 1 and rest[0] not in _ARTICLES:
            if said:  # ("take ... to white when green calls - actually make that yellow")
                after = _not_again(rest[len(phrase):], words[to + 1:end - len(said)])
                if any(w in _CALLS for w in phrase) or _not_again(after, said) != after:
                    return words[:m] + ["unclearfix"] + rest  # "... when green calls - no, yellow calls": the caller?
                return words[:to + 1] + phrase + said + after
            return words[:to + 1] + rest  # "to blue no wait green", "in the sink, no, the sofa"
        named = [j for j in range(start, end) if is_name(words[j])]
        if is_name(phrase[0]) and len(named) == 1 and (len(phrase) == 1 or end - start == 2 and not any(
                is_name(w) for w in phrase[1:])):  # ("When red, sorry, green calls, ...": the caller anew)
            j = named[0]  # "when red calls, sorry, I mean black, take ...": the one name taken back
            return words[:j] + phrase + words[j + 1:end] + rest[1:]
        c0 = max((j for j in range(s0, det) if words[j] == ","), default=s0) if det is not None else s0
        first = next((j for j in range(c0, det) if words[j] in _ARTICLES), None) if det is not None else None
        if first is not None and any(words[j] == "and" or words[j] in lx.COND_MARKERS_FLAT
                                     for j in range(first, det)):
            return words[:m] + ["unclearpick"] + rest  # "Close the fridge and the cabinet. The closet instead.": which?
        if det is not None:  # the phrase from its determiner to the first particle, preposition or comma
            np_end = next((j for j in range(det + 1, end) if words[j] in _PARTICLES or words[j] in
                           lx.TO_PREPS | lx.AT_PREPS or words[j] in _BOUNDARY), end)
            return words[:det] + phrase + words[np_end:end] + rest[len(phrase):]
    return None


_CALLS = {"call", "calls", "calling", "called", "rings", "ring", "phones", "buzzes", "when", "if", "whenever"}


def _said_with(words: list[str], to: int, end: int) -> list[str]:
    """The condition said after the destination taken back ('to white when green calls'), which
    the correction keeps; [] if none."""
    j = to + 1
    while j < end and words[j] in _ARTICLES:
        j += 1
    j += 1 + (j + 1 < end and words[j + 1] in ("building", "one", "place"))
    return words[j:end] if j < end and words[j] in lx.COND_MARKERS_FLAT else []


def _not_again(rest: list[str], taken: list[str]) -> list[str]:
    """The rest of a correction without its ', not white' when white is what it took back."""
    k = 0
    while k < len(rest) and rest[k] == ",":
        k += 1
    if rest[k:k + 1] != ["not"]:
        return rest
    m = k + 1
    while m < len(rest) and rest[m] in _ARTICLES:
        m += 1
    if m < len(rest) and rest[m] in taken and rest[m] not in _ARTICLES:
        m += 1 + (m + 1 < len(rest) and rest[m + 1] in ("building", "one", "place"))
        return rest[m:]
    return rest


def _instead(words: list[str], is_name=lambda w: False) -> list[str]:
    """The alternative a sentence turns down, dropped: 'to red instead of the green one', 'to
    green, not to blue', 'to green rather than blue' (to the clause's end); 'the same for green
    but to yellow': a new destination."""
    out = _turned_down(list(words))
    for k in range(2, len(out) - 2):
        if out[k - 1] == "," and out[k] == "but" and out[k + 1] == "not":
            end = next((j for j in range(k + 2, len(out)) if out[j] in (";", ".", "!", "?", ",")), len(out))
            named = [w for w in out[k + 2:end] if w not in lx.DETERMINERS]
            if 0 < len(named) <= 3 and is_name(named[0]) and all(w.isalpha() for w in named) and \
                    not any(w in out[:k] for w in named) and all(is_name(w) or w in _NAME_TAILS for w in named):
                out = out[:k - 1] + out[end:]  # "switch off the tv and the radio, but not the alarm clock"
                break
    for k in range(1, len(out) - 1):
        if out[k] == "but" and out[k + 1] in lx.TO_PREPS and "same" in out[max(0, k - 5):k]:
            return out[:k - 1 if out[k - 1] == "," else k] + out[k + 1:]
    for k in range(1, len(out)):
        w = out[k]
        two = tuple(out[k:k + 2])
        if two in (("instead", "of"), ("rather", "than")) or (w == "not" and out[k - 1] == "," and k + 1 < len(out)
                                                               and (out[k + 1] in lx.TO_PREPS | lx.AT_PREPS
                                                                    or _named_after(out, k, is_name))):
            end = next((j for j in range(k, len(out)) if out[j] in (";", ".", "!", "?") or
                        out[j] == "," and j > k + 1), len(out))
            start = k - 1 if out[k - 1] == "," else k
            return out[:start] + out[end:]
        if w == "not" and k + 1 < len(out) and (is_name(out[k - 1]) or out[k - 1] in ("on", "off", "open", "closed")):
            end = next((j for j in range(k + 1, len(out)) if out[j] in (";", ".", "!", "?", ",")), len(out))
            name = [x for x in out[k + 1:end] if x not in lx.DETERMINERS]
            begin = max((j + 1 for j in range(k) if out[j] in (";", ".", "!", "?", ",")), default=0)
            if 1 <= len(name) <= 2 and is_name(name[0]) and all(is_name(x) or x in _NAME_TAILS for x in name) and \
                    name[0] not in out[:k] and any(x in lx.ACTION_VERBS for x in out[begin:k]):
                return out[:k] + out[end:]  # "close the fridge not the closet": the one turned down, dropped
    return out


_WH = {"what", "where", "which", "who", "why", "how", "when", "whose"}
_IF_SO = (("if", "so"), ("if", "yes"), ("if", "it", "is"), ("if", "they", "are"), ("if", "it", "does"),
          ("when", "it", "is"), ("if", "that", "is", "the", "case"))


def _if_so(words: list[str]) -> list[str]:
    """'Is the radio on? If so, switch it off.' -> 'if the radio on, switch it off': a question
    that the next sentence takes as its condition."""
    for q in range(1, len(words) - 2):
        if words[q] != "?":
            continue
        nxt = q + 1
        while nxt < len(words) and words[nxt] == "?":
            nxt += 1
        hit = next((h for h in sorted(_IF_SO, key=len, reverse=True) if tuple(words[nxt:nxt + len(h)]) == h), None)
        if hit is None or nxt + len(hit) >= len(words) or words[nxt + len(hit)] in lx.PUNCT - {","} or \
                words[nxt + len(hit)] != "," and hit not in (("if", "so"), ("if", "yes")):
            continue  # ("Is the fridge open? If it is closed, ...": a condition of its own)
        start = max((k + 1 for k in range(q) if words[k] in (".", "!", "?", ";")), default=0)
        asked = words[start:q]
        if asked[:1] and asked[0] in ("is", "are"):
            asked = asked[1:]
        if not asked or any(w in lx.COND_MARKERS_FLAT or w in ("or", ",", "and") for w in asked) or \
                asked[0] in _WH | {"does", "do", "did", "can", "could", "will", "would", "has", "have"}:
            continue  # ("Is the tv on, or the radio?", "Does the tv work?", "Where is the mug?")
        rest = words[nxt + len(hit):]
        return words[:start] + ["if"] + asked + ([] if rest[0] == "," else [","]) + rest
    return words


_ALONE = (("alone",), ("be",), ("as", "it", "is"), ("as", "is"), ("where", "it", "is"), ("for", "now"),
          ("untouched",), ("as", "they", "are"))


def _left_alone(words: list[str]) -> list[str]:
    """'turn off the tv, the radio and the computer, actually leave the radio': the thing left
    alone comes out of the list before; 'turn off the computer but leave the tv alone': a thing
    no order names, left as it is, asks for nothing."""
    for k in range(1, len(words)):
        if words[k] != "leave" or words[k - 1] not in ("but", "and", ",", "actually", "just", ".", "?", "!"):
            continue
        j = k + 1
        while j < len(words) and words[j] in _ARTICLES:
            j += 1
        end = next((e for e in range(j, len(words)) if words[e] in lx.PUNCT or words[e] in
                    ("alone", "be", "as", "where", "for", "untouched", "on", "off", "open", "closed", "i", "because")),
                   len(words))
        thing = words[j:end]
        if not 1 <= len(thing) <= 2 or not all(w.isalpha() for w in thing):
            continue
        tail = next((t for t in _ALONE if tuple(words[end:end + len(t)]) == t), ())
        stop = next((e for e in range(end + len(tail), len(words)) if words[e] in lx.PUNCT), len(words))
        start = k - 1 if words[k - 1] in ("but", "and", "actually", "just") else k
        while start > 0 and words[start - 1] in (",", "but", "actually", "and"):
            start -= 1
        begin = max((b + 1 for b in range(start) if words[b] in (".", "!", "?", ";")), default=0)
        finish = next((e for e in range(k, len(words)) if words[e] in (".", "!", "?", ";")), len(words))
        if any(w in lx.COND_MARKERS_FLAT for w in words[begin:finish]):
            continue  # ("when the radio is on, turn off the tv but leave the radio alone": its condition)
        before = words[:start]
        reach = begin  # a sentence of its own leaves a thing of the list just before ("... the radio. Leave the tv.")
        if start == begin and begin and words[begin - 1] in (".", "!", "?"):
            reach = max((b + 1 for b in range(begin - 1) if words[b] in (".", "!", "?", ";")), default=0)
            if not (words[reach] in lx.ACTION_VERBS - lx.COPULAS or any(
                    w in ("please", "you") and words[i + 1] in lx.ACTION_VERBS for i, w in enumerate(words[reach:begin],
                                                                                                   reach))):
                reach = begin  # ("The tv and the radio are both on. Leave the tv, ...": no order to leave it out of)
        placed = end + 1 < len(words) and words[end] in ("on", "in", "inside", "at") and words[end + 1] in _ARTICLES
        if reach < begin and end < len(words) and (placed or words[end] in _LEFT_AS and not any(
                w in _LEFT_AS[words[end]] for w in words[reach:begin])):
            continue  # ("... Leave the radio off.", "... Leave the mug on the desk.": as the order has it)
        at = next((i for i in range(len(before) - len(thing), reach - 1, -1) if before[i:i + len(thing)] == thing),
                  None)
        listed = at is not None and (before[at - 1:at] in ([","], ["and"]) or before[at - 2:at - 1] in ([","], ["and"])
                                     or before[at + len(thing):at + len(thing) + 1] in ([","], ["and"]))
        if at is not None and not listed:
            continue
        if at is None and (thing in (["it"], ["them"], ["that"]) or any(
                words[b:b + len(thing)] == thing for b in range(begin))):
            continue  # "Turn the tv off. Leave the tv as it is.": the order taken back, never dropped
        if at is not None:  # out of the list: with its article and the comma or "and" before it
            a = at
            while a > 0 and before[a - 1] in _ARTICLES:
                a -= 1
            if a > 0 and before[a - 1] in (",", "and"):
                a -= 1
            elif at + len(thing) < len(before) and before[at + len(thing)] in (",", "and"):
                thing = thing + [before[at + len(thing)]]
            rest = words[stop:]
            tail_said = rest[1:next((e for e in range(1, len(rest)) if rest[e] in lx.CLAUSE_END), len(rest))]
            if rest[:1] == [","] and reach < begin and any(
                    w in lx.COPULAS or w in ("i", "we", "they", "he", "she", "am", "'s") for w in tail_said) and \
                    not any(
                    w in ("too", "also", "and", "well", "then", "but") or w in lx.ACTION_VERBS - lx.COPULAS
                    for w in tail_said):
                rest = ["."] + rest[1:]  # "... Leave the tv, the kids are watching.": a remark of its own
            elif rest[:1] == [","] and reach < begin:
                continue  # ("... Leave the radio, the tv too.": more than a remark after it)
            return before[:a] + before[at + len(thing):] + rest
        if tail and (stop == len(words) or words[stop] in lx.PUNCT):
            return words[:start] + words[stop:]
    return words


_NAME_TAILS = {"building", "one", "place", "clock", "table", "machine", "'s"}
# A state a thing is left in, and the words of an order it undoes ("... turn off the tv. Leave the tv on.")
_LEFT_AS = {"on": ("off", "close", "shut"), "open": ("close", "shut", "closed"), "off": ("on", "open"),
            "closed": ("open",), "shut": ("open",)}


def _named_after(out: list[str], k: int, is_name=lambda w: False) -> bool:
    """'to purple, not black': a bare name after the ', not' of a destination (a word or two up to
    the clause's end, with 'to' or 'at' among the few words before the comma)."""
    end = next((j for j in range(k + 1, len(out)) if out[j] in (";", ".", "!", "?", ",")), len(out))
    name = [w for w in out[k + 1:end] if w not in lx.DETERMINERS]
    return 1 <= len(name) <= 2 and is_name(name[0]) and all(is_name(w) or w in _NAME_TAILS for w in name) and \
        any(w in lx.TO_PREPS | lx.AT_PREPS for w in out[max(0, k - 5):k - 1])


_DONT = (("do", "not"), ("never",))


def _turned_down(out: list[str]) -> list[str]:
    """'don't take its goods to red, take them to green': an order turned down and the one given in
    its place; the first is dropped (both clauses must open with a verb of doing)."""
    for k in range(len(out)):
        if k and out[k - 1] not in _BOUNDARY:
            continue
        neg = next((n for n in _DONT if tuple(out[k:k + len(n)]) == n), None)
        if neg is None or k + len(neg) >= len(out) or out[k + len(neg)] not in lx.ACTION_VERBS:
            continue
        j = next((j for j in range(k + len(neg), len(out)) if out[j] in (",", ";", ".", "!", "?")), len(out))
        m = j + 1
        while m < len(out) and out[m] in ("but", "just", "instead", "rather", "please"):
            m += 1
        if j < len(out) and out[j] in (",", ";") and m < len(out) and out[m] in lx.ACTION_VERBS:
            v = k + len(neg) + 1
            while v < j and out[v] in _OBJECT_END | {"up", "down"}:
                v += 1  # "don't turn on the radio": the radio
            stop = next((i for i in range(v, j) if out[i] in lx.TO_PREPS | lx.AT_PREPS | _OBJECT_END), j)
            thing = [w for w in out[v:stop] if w not in ("up", "down")]
            rest = out[m:]
            end = next((i for i, w in enumerate(rest) if w in (",", ";", ".", "!", "?", "and", "then")), len(rest))
            pron = next((i for i in range(1, end) if rest[i] in ("it", "them")), None)
            same = out[m] == out[k + len(neg)] or "instead" in rest[:end] or (
                any(w in lx.TO_PREPS | lx.AT_PREPS for w in out[v:j]) and any(
                    w in lx.TO_PREPS | lx.AT_PREPS for w in rest[:end]))
            if not same:
                continue  # ("don't turn off the tv, just mute it": no order in its place)
            if pron is None and out[m] != out[k + len(neg)] and "instead" not in rest[:end]:
                continue  # "don't turn off the tv, turn off the radio": two orders, not one in place of another
            if pron is None and thing and thing != [w for w in rest[1:end] if w not in _OBJECT_END][:len(thing)] \
                    and "instead" not in rest[:end] and not any(w in lx.TO_PREPS | lx.AT_PREPS for w in out[v:j]):
                continue  # ("don't close the fridge, close the closet": another thing)
            if pron is not None and thing:  # "don't put the mug in the sink, put it in ...": the mug
                rest = rest[:pron] + thing + rest[pron + 1:]
                end += len(thing) - 1
            if end and rest[end - 1] == "instead":  # "..., take them to orange instead"
                rest = rest[:end - 1] + rest[end:]
            return out[:k] + rest
    return out


_OBJECT_END = {"on", "off", "open", "closed", "shut", "in", "into", "inside", "out", "back", "away", "there", "here"}


def _trailing(words: list[str]) -> list[str]:
    """Polite tails dropped where a clause ends (before a boundary or the end)."""
    out = list(words)
    i = 0
    while i < len(out):
        for p in _TAILS:
            k = len(p)
            if tuple(out[i:i + k]) == p and ((i + k == len(out) or out[i + k] in (",", ";", ".", "!", "?")) and i > 0
                                             or not i and out[k:k + 1] == [":"] and k + 1 < len(out)):
                del out[i:i + k + (not i)]  # (and a courtesy that heads the message: "When you get a second: ...")
                while i > 0 and i <= len(out) and out[i - 1] == "," and (i == len(out) or out[i] in _BOUNDARY):
                    del out[i - 1]
                    i -= 1
                break
        else:
            i += 1
    return out


_PHRASES = {("come", "across"): ("find",), ("comes", "across"): ("finds",), ("came", "across"): ("found",),
            ("stumble", "upon"): ("find",), ("run", "across"): ("find",)}


def _phrases(words: list[str]) -> list[str]:
    """Two-word verbs said in one word ('come across' -> 'find')."""
    out: list[str] = []
    i = 0
    while i < len(words):
        hit = _PHRASES.get(tuple(words[i:i + 2]))
        if hit:
            out += hit
            i += 2
            continue
        out.append(words[i])
        i += 1
    return out


# Adverbs a wrapper may carry ("I'd really appreciate it if", "could you just"): skipped in matching.
_SOFTENERS = {"really", "truly", "just", "so", "very", "much", "possibly", "perhaps", "maybe", "ever", "also",
              "terribly", "awfully", "kindly"}
# Wrappers that say "see that it happens", dropped only before a condition ("please make sure
# that whenever blue calls, its goods end up at green"); before a state they are the order itself.
_SEE_THAT = tuple(tuple(p.split()) for p in ("please make sure that", "please make sure", "make sure that",
                                              "make sure", "please ensure that", "ensure that", "see to it that"))
_COND_START = {"when", "whenever", "if", "once", "each", "every", "any", "should"}


def _wrapper_at(words: list[str], i: int) -> int:
    """How many words from i make a polite wrapper (softeners inside it included), or 0."""
    for p in _POLITE:
        j, k = i, 0
        while k < len(p) and j < len(words):
            if words[j] == p[k]:
                j, k = j + 1, k + 1
            elif k and words[j] in _SOFTENERS:
                j += 1
            else:
                break
        if k == len(p):
            while j < len(words) and words[j] in _SOFTENERS:  # "could you just ..."
                j += 1
            return j - i
    for p in _SEE_THAT:
        if tuple(words[i:i + len(p)]) != p:
            continue
        j = i + len(p) + (words[i + len(p):i + len(p) + 1] == [","])  # "Kindly ensure that, upon a call ..."
        if j < len(words) and (words[j] in _COND_START or words[j] == "upon"):
            _see_done(words, j)
            return j - i
    return 0


def _see_done(words: list[str], j: int) -> None:
    """'ensure that, upon a call from purple, purple's goods are brought to orange': after the
    condition, what is to be seen done ('are brought') is what should be ('should be brought')."""
    c = next((k for k in range(j, len(words)) if words[k] == ","), None)
    end = next((k for k in range(j, len(words)) if words[k] in (".", "!", "?", ";")), len(words))
    if c is None or c > end:
        return
    k = next((k for k in range(c + 1, end - 1) if words[k] in ("is", "are") and (
        words[k + 1] in _DONE or words[k + 1].endswith("ed") and len(words[k + 1]) > 4)), None)
    if k is not None and not any(w in lx.NEGATORS or w in ("be", "should", "must") for w in words[c + 1:end]):
        words[k:k + 1] = ["should", "be"]


# Participles of the verbs of a passive order ("are brought", "is taken")
_DONE = {"brought", "taken", "sent", "put", "left", "kept", "driven", "shut", "carried", "moved", "delivered",
         "returned", "switched", "turned", "closed", "opened", "placed"}


_RUN_ON_OPENERS = {"right", "ok", "okay", "so", "alright", "well", "now", "and", "also", "oh", "hey", "um", "uh"}


def _asks_later(words: list[str], i: int) -> bool:
    """Whether the sentence from i goes on to ask ("you could", "could you", "can you")."""
    end = next((k for k in range(i, len(words)) if words[k] in (".", "!", "?", ";")), len(words))
    seg = words[i:end]
    return any(tuple(seg[k:k + 2]) in (("you", "could"), ("could", "you"), ("can", "you"), ("would", "you"))
               for k in range(len(seg) - 1))


def _drop_polite(words: list[str]) -> tuple[list[str], bool]:
    out: list[str] = []
    polite = asking = False
    i = 0
    while i < len(words):
        if words[i] == "?" and asking:  # "Could you check the fridge? ...": a request, not a question
            out.append(".")
            asking = False
            i += 1
            continue
        if (not out or out[-1] in _BOUNDARY) and words[i] in ("could", "can", "would", "will") and \
                i + 1 < len(words) and words[i + 1] in lx.DETERMINERS and "be" in words[i + 2:i + 8]:
            i += 1  # "Could the microwave be switched off ...?": a polite passive
            polite = asking = True
            continue
        if (not out or out[-1] in _BOUNDARY) and words[i] in ("could", "can") and i + 1 < len(words) and \
                words[i + 1] in lx.DETERMINERS and "go" in words[i + 2:i + 6]:
            g = words.index("go", i + 2)  # "Could the newspaper go on the coffee table?": it should go
            words = words[:i] + words[i + 1:g] + ["should"] + words[g:]
            polite = asking = True
            continue
        if out and out[-1] not in _BOUNDARY and words[i] in ("can", "could", "would", "will") and \
                words[i + 1:i + 2] == ["you"]:
            start = max((k + 1 for k, w in enumerate(out) if w in _BOUNDARY), default=0)
            if all(w in _RUN_ON_OPENERS for w in out[start:]):
                del out[start:]  # "right can you ...": an opener with no comma
            elif out[start:start + 1] and out[start] in lx.COND_MARKERS_FLAT:
                out.append(",")  # "if there's an apple on the bed can you chuck it ...": the condition ends
            elif any(w in ("is", "are", "'s") for w in out[start:]) and not any(w in ("was", "were") for w in
                                                                                  out[start:]):
                out.append(".")  # "the fridge is open again can you close it": a statement, then the ask
        if words[i] == "so" and out and out[-1] not in _BOUNDARY and i + 1 < len(words):
            start = max((k + 1 for k, w in enumerate(out) if w in _BOUNDARY - {"and", "then"}), default=0)
            while start < len(out) and out[start] in _RUN_ON_OPENERS:
                start += 1
            j = i + 1
            while j < len(words) and words[j] in ("just", "please", "pls", "plz", "kindly", "then", "now"):
                j += 1
            end = next((e for e in range(j, len(words)) if words[e] in (".", "!", "?", ";")), len(words))
            if j < len(words) and words[j] in lx.ACTION_VERBS and out[start:start + 1] and \
                    out[start] not in lx.COND_MARKERS_FLAT and any(w in ("is", "are", "'s") for w in out[start:]) \
                    and not any(w in ("was", "were") or w in lx.COND_MARKERS_FLAT for w in out[start:]) and \
                    not any(w in lx.COND_MARKERS_FLAT for w in words[j:end]) and \
                    any(w in ("on", "off", "open", "closed", "shut", "in", "inside") for w in out[start:]):
                out.append(".")  # "the microwave is open again so just close it": a statement, then the order
                i = j
                continue
        if words[i] in ("maybe", "perhaps") and ((not out or out[-1] in _BOUNDARY) and _asks_later(words, i + 1)
                                                 or words[i + 1:i + 3] == ["you", "could"]):
            i += 1  # "maybe when white calls you could take ...": the hedge of a request, not a doubt
            polite = asking = True
            continue
        if not out or out[-1] in _BOUNDARY:
            n = _wrapper_at(words, i)
            if n and i + n < len(words):
                i += n
                polite = asking = True
                if i < len(words) and base_verb(words[i]) not in (None, words[i]):
                    words = words[:i] + [base_verb(words[i])] + words[i + 1:]  # "mind switching", "if you delivered"
                continue
        out.append(words[i])
        i += 1
    return out, polite


def _active(words: list[str], polite: bool = False) -> list[str]:
    """'X is to be VERBed REST' -> 'VERB X REST', within each stretch between boundaries. A bare
    'X gets VERBed' is turned only in a sentence that is an order (polite, or with a condition):
    'The radio sometimes gets switched off.' states what happens."""
    out: list[str] = []
    start, sentence = 0, 0
    for i in range(len(words) + 1):
        if i == len(words) or words[i] in (",", ";", ".", "!", "?"):
            end = next((k for k in range(i, len(words)) if words[k] in (";", ".", "!", "?")), len(words))
            order = polite or any(w in lx.COND_MARKERS_FLAT or w == "means" for w in words[sentence:end])
            seg = words[start:i]
            turned = _turn(seg, order, polite)
            out += _fronted(seg, order, words[i] if i < len(words) else ".",
                            end < len(words) and words[end] == "?") if turned == seg else turned
            if i < len(words):
                out.append(words[i])
                if words[i] in (";", ".", "!", "?"):
                    sentence = i + 1
            start = i + 1
    return out


def _turn(seg: list[str], order: bool = True, polite: bool = False) -> list[str]:
    if "means" in seg[1:]:  # "any call from black means black's goods go to red"
        i = seg.index("means")
        rest = seg[i + 1:]
        rest = rest[1:] if rest[:1] == ["that"] else rest
        return ["whenever"] + seg[:i] + [","] + _turn(rest, True)
    for i in range(1, len(seg)):
        if seg[i - 1] in lx.COND_MARKERS_FLAT:
            break  # "whenever it is ...": a condition, not a passive order
        for aux in _PASSIVE:
            k = len(aux)
            if tuple(seg[i:i + k]) == aux and i + k < len(seg) and (order or aux[0] not in ("get", "gets", "got")) \
                    and (polite or aux not in _SUBJUNCTIVE) and (aux != _NOUN_PASSIVE or order and i == 1 or order and (
                        seg[i - 1] not in lx.ACTION_VERBS | lx.MODALS | lx.COPULAS | _WANTING
                        and seg[i - 2] in lx.DETERMINERS | {",", ":", "its", "their", "his", "her", "my", "our"})):
                verb = base_verb(seg[i + k])
                if verb is not None and verb not in ("leave", "keep"):
                    return [verb] + _located(seg[:i]) + seg[i + k + 1:]
                if polite and aux in _SUBJUNCTIVE and seg[i + k] in ("back", "away", "in", "inside", "on", "onto") \
                        and i >= 1 and seg[i - 1] not in lx.PRONOUNS - {"it", "they"}:
                    return ["put"] + _located(seg[:i]) + seg[i + k:]  # "it'd be nice if the towel was back in ..."
                if polite and aux in _SUBJUNCTIVE and seg[i + k] in ("off", "on", "open", "closed", "shut") and \
                        i + k + 1 == len(seg) and i >= 1 and seg[i - 1] not in lx.PRONOUNS - {"it", "they"}:
                    return ["make"] + seg[:i] + seg[i + k:]  # "it would be nice if the tv was off"
        for arrive in _ARRIVE + _ARRIVE_TO:
            k = len(arrive)
            if tuple(seg[i:i + k]) == arrive and i + k < len(seg) and seg[i - 1] not in ("that", "which", "who") \
                    and (order or arrive not in _BARE_ARRIVE):
                # (not "the towels that end up on the bed": where they are; nor "the remote always ends
                # up on the sofa", a bare present outside an order: what keeps happening)
                j = i + k
                while j < len(seg) and seg[j] in ("up", "back", "over"):
                    j += 1
                preps = lx.TO_PREPS if arrive in _ARRIVE_TO else lx.TO_PREPS | lx.AT_PREPS
                if j < len(seg) and arrive[-1] == "bound" and seg[j] == "for":
                    return ["take"] + _located(seg[:i]) + ["to"] + seg[j + 1:]  # "are bound for yellow"
                if j < len(seg) and seg[j] in preps and (arrive[-1] != "bound" or seg[j] in lx.TO_PREPS):
                    return ["take"] + _located(seg[:i]) + seg[j:]
    return seg


# Verbs a speaker of another word order puts after what they move ("his goods you bring to black")
_FRONT_VERBS = {"bring", "take", "deliver", "carry", "send", "put", "move", "place", "drop", "haul", "ship", "return"}
_FRONT_STARTS = {"the", "his", "her", "their", "its", "goods", "stuff", "things", "parcels", "cargo", "to", "into",
                 "in", "on", "onto"}
_NOT_BEFORE_VERB = {"to", "will", "should", "must", "can", "could", "would", "please", "and", "or", "then", "not",
                    "do", "i", "we", "they", "he", "she", "'s", "is", "are", "be", "that", "which", "who", "never",
                    "always", "also", "just", "you"}


def _fronted(seg: list[str], order: bool, boundary: str = ".", asked: bool = False) -> list[str]:
    """'his goods you bring to black', 'to orange take', 'the towel in the closet you put it':
    the thing (or place) said before the verb, turned round to the verb first. Only where the
    verb ends the stretch, follows 'you', or the sentence is an order (it has a condition); never
    in a question, nor where more follows 'you' and the verb ('The apple you put in the fridge
    went bad.', '..., wrong place.')."""
    if not seg or seg[0] not in _FRONT_STARTS or asked:
        return seg
    v = next((k for k in range(1, len(seg)) if seg[k] in _FRONT_VERBS), None)
    if v is None or any(w in lx.ACTION_VERBS | lx.MODALS | lx.COPULAS | lx.COND_MARKERS_FLAT and w not in _SAME_GOODS
                        for w in seg[:v]) or \
            any(w in lx.COPULAS for w in seg[v + 1:]):
        return seg  # ("the goods you take to black are heavy": a statement)
    you = seg[v - 1] == "you" and (v < 2 or seg[v - 2] not in ("that", "which", "if", "when", "what"))
    if you and not order and (boundary not in lx.CLAUSE_END or seg[v + 1:] not in ([], ["it"], ["them"])):
        return seg  # (what was done, said of the thing: no order turned round)
    last = v == len(seg) - 1
    if not (you or last or order) or not you and seg[v - 1] in _NOT_BEFORE_VERB and not (
            last and v >= 2 and seg[v - 2] in lx.TO_PREPS):
        return seg
    before = seg[:v - 1] if you else seg[:v]
    after = seg[v + 1:]
    if after[:1] in (["it"], ["them"]) and any(w not in lx.TO_PREPS | lx.AT_PREPS for w in before):
        after = after[1:]  # "the towel, in the closet you put it": 'it' is the towel said first
    return [seg[v]] + before + after


def _located(subject: list[str]) -> list[str]:
    """The subject of a passive, with a place it is at marked as where it is, not where it goes:
    'books on the kitchen table (should go back on the shelf)' -> 'books that are on the kitchen
    table', which the clauses stage reads as the condition."""
    k = next((i for i in range(1, len(subject)) if subject[i] in ("on", "in", "inside", "at")), None)
    return subject if k is None else subject[:k] + ["that", "are"] + subject[k:]


_VERBS = (lx.ACTION_VERBS | lx.PUT_VERBS | lx.MOVE_VERBS | lx.DELIVER_VERBS | lx.PICK_VERBS | lx.DROP_VERBS
          | set(lx.VERB_VALUES) | lx.PARTICLE_VERBS | {"end"})
