"""The English the instruction interpreter reads, by role.

No world's names live here: entities, places, state values and their own surface words come
from the world's Vocabulary. What is here is the language around them: condition markers
("as soon as"), verbs and particles that set a state ("switch ... off"), prepositions that
name a destination, negators, words of people, call synonyms keyed on the state value they
stand for, and the words that mark an instruction with no action ("ignore it").

Words are compared in a light normal form: lower case, with a plural "s" dropped from words of
four letters or more (`norm`), the same rule the retriever's tokenizer uses.
"""

from __future__ import annotations

import re
from functools import lru_cache


def norm(word: str) -> str:
    """'towels' -> 'towel', 'calls' -> 'call'; short words and '-ss' words stay."""
    if len(word) > 3 and word.endswith("s") and not word.endswith("ss"):
        return word[:-1]
    return word


_SUBS = (
    (r"[\u2018\u2019\u02bc`\u00b4]", "'"), (r"[\u201c\u201d]", '"'),
    (r"\bit's (goods|stuff|cargo|load|gear|parcels|packages|things|freight)\b", r"its \1"),  # "take it's goods"
    (r"\b(?:blew)(?= (?:building|place|one|calls?|rings?|phones?|'s)\b)", "blue"),  # what speech-to-text hears
    (r"\b(?:read|reed)(?= (?:building|place|one|calls?|rings?|phones?)\b)", "red"),
    (r"\b(to|at|from|till|and|or) (the )?blew\b", r"\1 \2blue"),
    (r"\b(?:were|was|used to be|used to go|have been|had been)(?: going| sent| taken)? to (?:the )?\w+"
     r"(?: building| one)?,? but (?:now|from now on|these days|from today) (?:it is |it's |its |they go to |"
     r"they are going to |they will go to |it goes to |they should go to |it should go to |they go |go to )?"
     r"(?:the )?(?=\w+(?: building| one)?\s*(?:[.!?,;]|$))", "go to "),  # "... were going to blue but now it's green"
    (r"\bthanks a (?:mil|million|bunch|ton|heap|lot)\b", "thanks"),
    (r"(\w)[-\u2013\u2014]\s+(?=sorry|no\b|wait|i mean|actually|er\b|um\b|uh\b)", r"\1, "),  # "When yellow- sorry, ..."
    (r"(^|[.!?;]\s*|,\s*|\s[-\u2013\u2014]+\s*)(?:(?:ok|okay|so|oh|hmm|right|um|uh)[,\s]+)?(?:(?:a |one )?"
     r"(?:slight |small |little |quick |tiny )?change (?:of|in|to the) plans?|new plan|plan change|"
     r"(?:the )?plans? (?:have |has )?changed|on second thoughts?|second thoughts?)\s*[:,!.\-\u2013\u2014]*\s*",
     r"\1actually, "),  # "Change of plan: ...": a correction
    (r"\b(?:tee|tea|t) ?vee\b|\b(?:tee|tea) v\b", "tv"), (r"\b(can|could|would|will) you to\b", r"\1 you"),
    (r"\b(inside|outside) of\b", r"\1"), (r"\bcomma\b", ","), (r"\b(?:full stop|period)(?=\s*$)", "."),
    (r"\b(?:ngl|tbh|fr|imo|lowkey|deadass)\b", " "),
    (r"\b(to|at|in|into|onto|inside|on(?= (?:the|my|your|our) )) (the |my |your |our )?(\w+)( building| one)? not "
     r"(?:to |at |in |into |on |onto )?(?:the |my |your |our )?"
     r"(?!now\b|yet\b|today\b|tonight\b|tomorrow\b|again\b|ever\b|always\b|there\b|here\b|until\b|till\b|before\b|"
     r"after\b|if\b|when\b|unless\b|that\b|this\b|it\b|them\b)\w+(?: building| one)?(?=\s*(?:[.!?,;]|$))",
     r"\1 \2\3\4"),  # "their goods go to green not purple": the one named first
    (r"\b(could|can|would|will) (?:the|my|our) (?:van|truck|driver|lorry|robot|courier)\b", r"\1 you"),
    (r"^\s*(?:(?:are )?(?:you|u) (?:there|around|about|free)|anyone there|hello)\s*\?+", " "),
    (r"(?<!or )(?<!and )\b(\w+)( building| one| place)? (?:gets|receives|should get|will get|takes delivery of) "
     r"(?:the|their|its|all the) (goods|stuff|parcels|cargo|load|freight)\b", r"the \3 go to \1\2"),
    (r"\b(\w+) (?:has|have) (?:some )?(goods|stuff|parcels|things|cargo|freight) (?:to send|to go|to be sent|to ship|"
     r"for) to\b", r"\1's \2 go to"),  # "purple has goods to send to red whenever they call"
    (r"\b(?:i|we) (?:want|need|would like|'d like)((?: the| all)? (?:\w+'s|its|their) (?:goods|stuff|parcels|cargo|"
     r"freight|things)) (?:at|to|in)\b", r"\1 should go to"),  # "I want black's goods at blue"
    (r"\b(calls?|calling|called) in\b", r"\1"),
    (r"(\w)'s own\b", r"\1's"), (r"\b(its|their|his|her) own\b", r"\1"),  # "pick up yellow's own goods"
    (r"\b(when|whenever|if|once|until|till) (the )?(\w+)( building| place| one)? (?:cause|cawls|coles)\b",
     r"\1 \2\3\4 calls"),  # "when yellow cause": what speech-to-text hears for "calls"
    (r"\b(?:the|a) (?:kitten|chicken) table\b", "the kitchen table"), (r"\b(?:the|a) (?:sync|zinc)\b", "the sink"),
    (r"^\s*(?:two|three|four|a few|a couple of|some) (?:things|rules|jobs|tasks|requests|instructions)\s*[.:]", " "),
    (r"(^\s*|[.;!?]\s*)(?:one|two|three|four|five|first|second|third|firstly|secondly|thirdly|lastly|finally)\s*:",
     r"\1 "),  # "Two rules. One: ... Two: ..."
    (r"\b(?:a |any |each |every )?(?:pickup|pick-up|pick up|collection) (?:request|call)s? from\b",
     "when there is a call from"),
    (r"(?<=[,(])\s*not (?:now|yet|again|today|tonight|tomorrow|just yet)\b", " notnow "),  # ", not now": a delay
    (r"\bnot (?:now|just yet|today|tonight|tomorrow)(?=\s*(?:[.!?,;)]|$))", " notnow "),  # "... off not now"
    (r",\s*i mean\s*,(?!\s*(?:the )?\w+(?: building| one)?\s*(?:[.!?]|$))", ","),
    (r"\b(?:apart from|besides)\b", " except "),
    (r"\b(?:i(?: am|'m) )?(?:not (?:so |too |quite |entirely |totally |really |100% )?|un)(?:sure|certain|positive)\b",
     " notsure "),  # "I'm not sure you should ...": a doubt, never "I think"
    (r"\bi(?: am|'m) (?:pretty |quite |fairly |very |so |almost )?(?:sure|certain|positive)\b", " i think "),
    (r"(^|[,.!?;]\s*|\band |\bso |\banyway |\bactually )(?:i (?:think|guess|reckon|believe|suspect)|i am pretty sure)"
     r"(?: that)? (?=(?:i|we|someone|somebody|the|my|you) )", r"\1"),  # "I think I left the closet open"
    (r"\bdrop(?:-| )?off (at|to)\b", r"drop \1"),
    (r"(^|[\n:;]|\s)\s*\(?[1-9][.)]\s+(?=[a-z])", r"\1 ; "),  # a numbered list: "1) mug back 2) alarm off"
    (r"\bthats\b", "that is"),
    (r"(^|[,.!?;]\s*)(?:go |head |drive )?(?:straight |right |directly |over )?to (the )?(\w+)( building| one)? with "
     r"(their|its|the|his|her) (goods|stuff|parcels|load|things|cargo)\b", r"\1 take \5 \6 to \2\3\4"),
    (r"\b(?:could|can|would) (it|they|them|the \w+) (?:go|be put|be moved|be placed|be returned|be taken)( back)?"
     r"(?= (?:on|in|into|onto|inside|to|back|where)\b)", r"please put \1\2"),  # "could it go on the desk?"
    (r"(^|[.!?]\s*)for the (?:second|third|fourth|fifth|hundredth|millionth|last) time,\s*", r"\1 "),
    (r"\b(?:get|grab|pull|fish|fetch) (it|them) out (?=and |then |, ?)", r"take \1 out "),
    (r"\bat your (?:earliest )?convenience\b", " "),
    (r"^\s*it would be (?:greatly |much |really |very much )?appreciated if\b", "please make sure"),
    (r"\b(leave|keep) (the \w+) (?:where it is|as it is|alone|be),? but\b", " "),  # "Leave the plate where ..., but"
    (r"\bsame (?:destination|place|drop(?:-off| off)?|spot|address|building|deal|again|as before|as above)"
     r"(?=\s*(?:[.!?;,]|$))", "do the same"),  # "If green calls, same destination."
    (r"(^|[.!?;]\s*)also,? (when|whenever|if|once) ((?:the )?\w+(?: building| one)? (?:calls?|rings?|phones?))"
     r"\s*(?=[.!?;]?\s*$)", r"\1 \2 \3, do the same"),
    (r"\b(?:is|are) (?:headed|heading|bound|destined) (?:for|to)\b", "go to"),
    (r"(?<!'s )\b(?:the )?load (goes|go|should go|must go|heads)\b", r"the goods \1"),
    (r"\b(?:so |and )?(?:take it easy|drive safe(?:ly)?|stay safe|be careful out there|mind how you go)\b", " "),
    (r"\bwhere(?: is|'s) ((?:the|my|your|our) \w+(?: \w+)?)\s*\?\s*(?:oh|ah|found it)?,?\s*(?:it is |it's |there,? )?"
     r"((?:on|in|inside|under) (?:the |my )?\w+(?: \w+)?)\s*[.!]", r"\1 is \2."),  # "Where's the X? Oh, on the bed."
    (r"\b((?:if|when|whenever|once|while) [^.!?]*?\b(?:is|are) (on|off|open|closed|running)\b[^.!?]*?)\bmake sure "
     r"(the \w+) (?:is not|isn't|aren't|are not)(?=\s*(?:[.!]|$))", r"\1make sure \3 is not \2"),
    (r"\bmake (the \w+|it) out(?=\s*(?:[.!?,;]|please|$))", r"turn \1 off"), (r"\bde\b", "the"),
    (r"\bif (?:you|u) could (.+?),? that(?: would|'d| will|'ll) be (?:lovely|great|amazing|brilliant|perfect|nice|fab|"
     r"ace|wonderful|fantastic|a big help|a help|helpful|super|awesome|ideal|one (?:less )?thing off my (?:list|mind)|"
     r"one (?:less|fewer) thing(?: to (?:worry|think) about)?|"
     r"a (?:weight|load) off my mind|a lifesaver|a life saver)\b", r"please \1"),
    (r"\b(?:plase|pleas|pleae|pleese|pleeze|pleez|plis|pliz|pleaze|pleasee+)\b", "please"),
    (r"\brn\b", "now"),
    (r"(^|[.!?,:]\s*)(?:please |kindly )?be advised(?: that)?\s*[:,]?", r"\1 "),  # "Van two, be advised: ..."
    (r"(?<=[.!?])\s*(?:over and out|over|copy|copy that|roger|roger that)\s*[.!?]*\s*$", " "),  # radio talk
    (r"\b(?:won'?t|will not|wont|doesn'?t|does not|never) stop (calling|ringing|phoning|buzzing)\b", r"keeps \1"),
    (r"\b(must|should|shall) to\b", r"\1"),  # "you must to bring"
    (r"\bthe (?:driver|van|courier|truck)(?= (?:shall|should|must|will|is to|needs to|has to)\b)", "you"),
    (r"\b(goods|stuff|things|parcels?|packages?|cargo|load|boxes)(?: should| must| will)? head(?:s)? (?=to\b)",
     r"\1 go "),  # "orange's goods head to black"
    (r"\bso like(?= (?:if|when|whenever|just)\b)", "so"), (r"(?<=\w) k\s*$", " "),  # "ok so like if ... k"
    (r"(^|[.!?]\s*)(?:a |quick |little |short )?note (?:for|to) (?:the |my |our )?(?:robot|bot|you|driver|van|team)"
     r"\s*[.!:]", r"\1 "),  # "Note for the robot. ..."
    (r"(^|[.!?]\s*)(?:can|could|would|will) (?:you|u) do me a (?:favou?r|solid)\s*\?", r"\1 "),
    (r"(^|[.!?,]\s*)(?:so |and )?(?:(?:i am|i'm|im) )?sorry to (?:bother|trouble|pester|bug|disturb) (?:you|u)"
     r"(?: again| like this| so late| so early| on a sunday)?\s*(?:[.!,]|$)", r"\1 "),
    (r"\b(goods|stuff|things|parcels?|packages?|cargo|load|boxes|deliver(?:y|ies))(?: is|'s| are|'re) going (?=to\b)",
     r"\1 go "),  # "their stuff's going to purple"
    (r"\s*\b(?:yaar|yar|ji|na)\s*(?=[.!?]*\s*$)", " "),
    (r"(^|[.!?]\s*)(?:please )?(?:note|see|find) (?:the )?following(?: \w+)?\s*[.:]", r"\1 "),  # an opener
    (r"\b(the \w+(?: \w+)?|it) (?:can|may|could) (?:stay|remain|be left) (?=(?:as it is|as is|where it is|alone|like "
     r"that|how it is|the way it is|however it is)(?:\s*(?:though|too))?\s*(?:[.!,;]|$))", r"leave \1 "),
    (r"\b(leave|keep) (the \w+(?: \w+)?|it) (?:however|whatever way|whichever way) it is\b", r"\1 \2 as it is"),
    (r"\bmake (the \w+|it) to be\b", r"make \1"), (r"\bplease you\b", "please"),
    (r"\bcn\b", "can"), (r"\bda\b", "the"),  # "cn u put da towel ..."
    (r"^\s*(?:ugh|urgh|argh|meh|omg|jeez|gosh|blimey|sigh|phew|whew|welp|ooh|ahh)\b[\s,.!]*", " "),  # "ugh mug in sink"
    (r"(^|[.!?]\s*)(?:when|whenever|if) (?:you|u)(?: have|'ve| get| got|'ve got) (?:a|the) (?:moment|minute|sec|second|"
     r"chance|mo|min)\s*,\s*", r"\1 "),  # "When you've a moment, ..."
    (r"(^|[.!?]\s*)(?:please )?(?:take|get|grab|pull|fish) (the \w+) out of (the \w+(?: \w+)?) and (?:put|place|pop|"
     r"stick|move) (?:it|them)\b(?![^.!?]*\band\b)", r"\1\2 is in \3. take it out and put it"),
    # ("Take the mug out of the sink and put it away.": where it is, then the order)
    (r"(^|[.!?,]\s*)(?:please,? )?(?:you|u) can (?=(?:make|put|close|open|turn|switch|take|bring|shut)\b)",
     r"\1please "),  # "Please, you can make the TV off?"
    (r"(^|[.!?]\s*)(?:is|it is|it's) (?:it )?possible (?:to |you |for you to |that you )?"
     r"(?=(?:make|put|close|open|turn|switch|take|bring|shut)\b)", r"\1please "),
    # ("Is possible put apple on the table of kitchen?")
    (r"\b(?:not|don't|do not|never|no)\b[^.!?;,\n]*?\s[-\u2013\u2014]+\s+(?:on|off|open|closed|shut)\b", " negnote "),
    (r"(^|[.!?;\n]\s*)((?:the )?[a-z]+(?: [a-z]+)?)\s+[-\u2013\u2014]+\s+(on|off|open|closed|shut)(?=\s*(?:[.!;]|$))",
     r"\1\2 \3"),  # "Alarm clock - off. Computer - off."
    (r"(^|[.!?]\s*)why (is|are) (the [\w ]+?) ((?:on|in|inside) [\w ]+?)\s*\?+", r"\1\3 \2 \4."),  # rhetorical
    (r"\s+(?:after|afterwards|after that)(?=\s*[.!]?\s*$)", " "),  # "... and shut the closet after"
    (r"(^|[.!?]\s*)(?:there is |there's )?no (?:rush|hurry|pressure|stress)(?: at all| whatsoever)?"
     r"\s*(?:[,.!]|\s-)\s*(?:but )?",
     r"\1 "),  # "No rush at all, but could you ..."
    (r",?\s*\b(?:for (?:some|whatever) (?:strange |odd |unknown )?reason|(?:god|who|heaven) knows why|of all places)\b",
     " "),  # "the plate's on the bed for some reason": said in passing
    (r"\b(open (the \w+)(?:,| and| then|, then|, and) )take (the \w+|it|them) out (?=and |then |, ?)",
     r"\1take \3 out of \2 "),
    (r"\btake (it|them) out (?:and |, ?|then |and then )(put|place|set|stick|pop|move|leave) (?:it|them)\b", r"\2 \1"),
    (r"\b(?:swing|stop|drop|pop|come|pass|nip) (?:by|round|over to|by at) (?=(?:the )?\w+(?: building| one| place)? "
     r"(?:when|whenever|if|once|as soon as|and|to)\b)", "go to "),  # "swing by green when they call": a visit
    (r"\b(to|at|till) (the )?(?:read|reed)(?=\s*(?:[.!?,;]|$)| building| one)", r"\1 \2red"),
    (r"\bwon't\b", "will not"), (r"\bcan't\b", "can not"), (r"\bcannot\b", "can not"),
    (r"\bshan't\b", "shall not"), (r"\bain't\b", "is not"), (r"n't\b", " not"),
    (r"\b(it|that|there|what|here|who|this)'s\b", r"\1 is"), (r"\btheres\b", "there is"),
    (r"\bon (?:a |any )?call from\b", "upon a call from"),
    (r"\bupon (?:the )?receipt of (?:a |any )?(?:call|request|pickup request) from\b", "upon a call from"),
    (r"(^|[.!?]\s*)(?:incoming |any )?calls? from (the )?(\w+)( building)?\s*:", r"\1 when \2\3\4 calls,"),
    (r"\bit all (goes|go|should go|needs to go|has to go)\b", r"the goods \1"),
    (r"\b(is|are|was|were|does|do|did|has|have|had|should|would|could|must)nt\b", r"\1 not"),
    (r"\b(dont)\b", "do not"), (r"\b(wont)\b", "will not"), (r"\b(cant)\b", "can not"),
    (r"\b(?:cud|cld|culd|coud|cood|kud|kould)(?= (?:you|u|ya|yu|the|someone|somebody)\b)", "could"),
    (r"\b(?:wud|wld|woud|wuld)(?= (?:you|u|ya|yu)\b)", "would"), (r"\b(?:cn|kan|cann)(?= (?:you|u|ya|yu)\b)", "can"),
    (r"\b(?:ya|yu)(?= (?:close|open|turn|switch|put|take|bring|shut|move|deliver|drop|pick|grab|get|carry)\b)", "you"),
    (r"(^|[.!?;,]\s*|\band )(?:than|thn|thne)\b(?= (?:close|open|turn|switch|put|take|bring|shut|move|deliver|drop|"
     r"pick|grab|carry|get)\b)", r"\1then"),  # "... Than close it.": a slip of "then"
    (r"(^|[.!?]\s*)((?:(?:so|ok|okay|but) )?(?:anyway|anyways|anyhow))\s+(?=(?:could|can|would|will|please|pls|"
     r"kindly)\b)", r"\1\2, "),  # "... my gran gave it to me. Anyway could you ...?"
    (r"\(\s*(?:(?:it )?(?:was not|wasn't|wasnt)|not)(?: done)? (?:by )?(?:me|us|mine|my fault|our fault)"
     r"(?:\s+(?:lol|haha|honestly|obviously|i swear|for once|btw|this time))*\s*[!.]*\s*\)", " "),
    (r",\s*(?:and )?(?:(?:it )?(?:was not|wasn't|wasnt)|not) (?:by )?(?:me|us)(?: (?:lol|haha|obviously|i swear|"
     r"for once|btw))?\s*(?=[,.;!?])", ""),  # "Fridge was left open again (not by me lol)": who did it, aside
    # "... open again so could you shut it"
    (r"(?<=\w)(?<!\bif)\s+(so|and|but) (?=(?:could|can|would|will) (?:you|u) (?:\w+ )?(?:it|them)\b)", r", \1 "),
    # a dispatcher's radio: who is called, and the words that only keep the line ("Van two, come in.", "Copy?")
    (r"^\s*(?:this is )?(?:dispatch|base|control|hq|the office)(?: here)?(?: to| for| calling)? (?:all )?"
     r"(?:vans?|units?|"
     r"trucks?|drivers?|cars?|lorr(?:y|ies))(?: (?:\d+|one|two|three|four|five|six|seven|eight|nine|ten))?"
     r"(?:\s*,?\s*(?:over|come in|do you copy|this is (?:dispatch|base|control)))?\s*[,.!:]", " "),
    (r"(^|[.!?]\s*)(?:(?:van|unit|truck|driver|car|lorry) (?:\d+|one|two|three|four|five|six|seven|eight|nine|ten)\s*,?"
     r"\s*)?(?:come in|do you copy|you copy|copy|over|over and out|roger that|roger|ten four)\s*[?.!]+", r"\1 "),
    (r"\bwhere (does|do|should|would|will) ([a-z' ]{1,40}?) (?:normally |usually |actually )?(?:live|belong|"
     r"sit|stay|get kept|go back)\s*\?", r"where \1 \2 go?"),  # "Where does the towel live? The closet."
    # "... to green and do the same for yellow"
    (r"(?<=\w)\s+(and|then)\s+(?=(?:please )?(?:do|does) the same (?:for|with)\b)", r", \1 "),
    # "put the towel back and the book on the desk": 'back' is the towel's own place; the book has its own
    (r"\b(put|pop|place|return|stick|move|bring|take)((?: (?:the|my|your|that|this))? \w+(?: \w+)?) (back|away)"
     r",? (and|then|and then) (?=(?:the|my|your|that|this) (?:\w+ ){1,3}?(?:on|in|into|onto|inside|to)\b)",
     r"\1\2 \3, \4 \1 "),
    (r"(^|[.!?]\s*)(?:about|re|regarding|concerning|as for|as to) (the|my|your|our) ([a-z]+(?: [a-z]+)?)\s*[:,\-]\s*"
     r"(?:it's|it 's|it is|its)\s+", r"\1\2 \3 is "),  # "About the book: it's on the kitchen table again."
    (r"\bu\b", "you"), (r"\bur\b", "your"), (r"\bpls\b|\bplz\b", "please"), (r"'re\b", " are"), (r"'ll\b", " will"),
    (r"'ve\b", " have"), (r"'d\b", " would"), (r"\bi'm\b", "i am"),
    (r"(\w)s'(?=\s|$)", r"\1s"),  # plural possessive: "the buildings' goods"
    (r"\s+[-\u2013\u2014]+\s+(?=(?:whenever|when|if|once) (?:it|they|he|she) (?:does|do|calls?|rings?|phones?)\b)",
     ". "),  # "yellow's been calling a lot - whenever they do, ...": the statement, then its condition
    (r"(\w)'s\b", r"\1 's"), (r"_", " "), (r"(\w)[\u2013\u2014]+(?=\w)", r"\1, "),  # "dishwasher\u2014sorry"
    (r"(\w)-(?=\w)", r"\1 "), (r"\s+[-\u2013\u2014]+\s+", ", "),
    (r"\bno one\b", "nobody"), (r"\b(?:as soon as possible|as quickly as possible|asap)\b", " "),
    (r"\bas and when\b", "whenever"), (r"\b(the|its|their|that|this|each|a) load\b", r"\1 goods"),
    (r"\btheirs\b", "their goods"), (r"\b(?:sings?|sang|shouts?|yells?|calls?) out\b", "calls"),
    (r"\b(?:hits?|hitting) (?:us|me|you) up\b", "calls"),
    (r"\bgives? (?:us|me|you) a (?:bell|buzz|ring|shout)\b", "calls"),
    (r"\bfor (?:a (?:while|bit|long time|moment|minute|second|few minutes)|a long while|long|ages|too long|"
     r"some time|hours|days)\b", " awhile "), (r"\ba while\b", " awhile "),
    (r"\b(?:the )?(?:very )?first time\b", " firsttime "),
    (r"\b(calls?|calling|rings?|phones?) (first|last)\b", r"\1 call\2 "),  # "whoever calls first": an order of calls
    (r"\b(?:only once|just once|one time only)(?=\s*(?:[.!?,;]|$))", " onceonly "),
    (r"&", " and "), (r"\s\+\s", " and "), (r"\bb/c\b", " because "), (r"\bbldgs?\b|\bblds?\b", "building"),
    (r"\bits (been|got|gone)\b", r"it has \1"), (r"->|=>|\u2192|\s=\s", ", "), (r"\bbut only\b", "only"),
    (r"\b(?:at all times|all the time|all day long|day and night|around the clock|24/7)\b", "always"),
    (r"\b(?:need|needs|has|have) to end up (?:at|in)\b", "should go to"), (r"(?<!to )\bends? up at\b", "goes to"),
    (r",? which (?:it|they|he|she) (?:does|do)(?: a lot| often| all the time| quite a bit| sometimes| a fair bit)?"
     r"(?: lately| these days| recently)?\b,?", " ,"),
    (r"\b(?:please |kindly )?do the needful\b(?: and| to)?", " "),  # "kindly do the needful and close ..."
    (r"\b(please|pls|plz|kindly|and) (on|off) (?=the |my |your )", r"\1 turn \2 "),  # "kindly off the tv"
    (r"\bwhere (it|they) (?:lives?|goes|go|should be|ought to be)\b", r"where \1 belongs"),
    (r"\b(?:vice versa|the other way (?:a)?round|conversely)\b", " viceversa "),
    (r"\bthe reverse (?:for|with) (?=\w)", " viceversa "),  # "The reverse for red."
    (r"\b(?:and )?the (?:reverse|opposite)(?=\s*(?:[.!?;,]|$))", " viceversa "),
    (r"\bya\b", "you"), (r"\b(?:ring|rings|rang|ringing) (?:up|in|through)\b", "calls"),
    (r"\bthe (\w+) (?:lot|mob|crowd|folks|people|guys|gang|team)\b(?= (?:rings?|calls?|phones?|gives?|hits?|buzz))",
     r"the \1"),
    (r"\b(?:you |we |i )?(?:get|gets|got|receive|receives) a (?:call|ring|request|pickup request) from\b",
     "there is a call from"),
    (r"\b(take|bring|carry|move|deliver|drop|haul|run|ship|send) the lot\b", r"\1 the goods"),
    (r"\bthere (stuff|goods|gear|things|parcels|packages|cargo|freight)\b", r"their \1"),
    (r"\b(it|them|stuff|goods|gear|things|parcels|packages|cargo|load|freight) (?:2|too|two) "
     r"(?!when|whenever|if|once|please|as|and|but|then|now|too)(?=\w)", r"\1 to "),
    (r"\b((?:take|bring|carry|run|haul|move|deliver|send|ship|drop)\b[^.,;!?]*?\b(?:it|them|stuff|goods|gear|things|"
     r"parcels|packages|cargo|load|freight)) (?:till|until|upto|unto) "
     r"(?=(?:the )?(?:building )?\w+(?: building| one| place)?"
     r"\s*(?:[.!?,;]|$))", r"\1 to "),  # "take its goods till purple" (not "keep them until green calls")
    ("\U0001f4fa", " tv "), ("\U0001f4fb", " radio "), ("\U0001f4bb", " computer "), ("\U0001f4f1", " phone "),
    ("\u23f0", " alarm clock "), ("\U0001f34e", " apple "),
    ("[\U0001f4d6\U0001f4da\U0001f4d5\U0001f4d7\U0001f4d8]", " book "),
    ("\U0001f4f0", " newspaper "), ("[\U0001f4de\u260e]\ufe0f?", " calls "),
)
_TOKEN = re.compile(r"[a-z0-9]+|'s|[,;:.!?]")


def words(text: str) -> list[str]:
    """Lower-case words, "'s" and punctuation of a text, contractions expanded."""
    return list(_words(text))



@lru_cache(maxsize=4096)
def _words(text: str) -> tuple[str, ...]:
    t = text.lower()
    for pattern, repl in _SUBS:
        t = re.sub(pattern, repl, t)
    return tuple(_TOKEN.findall(t))


PUNCT = {",", ";", ":", ".", "!", "?"}
CLAUSE_END = {";", ".", "!", "?"}

# -- conditions ------------------------------------------------------------------------------
# Longest first. "should" counts only at the start of a clause ("Should the green building call").
COND_MARKERS: tuple[tuple[str, ...], ...] = tuple(sorted((
    ("if",), ("when",), ("whenever",), ("once",), ("while",), ("whilst",), ("unless",), ("upon",),
    ("in", "case"), ("in", "case", "of"), ("just", "in", "case"), ("in", "the", "event", "that"),
    ("in", "the", "event", "of"), ("each", "time"), ("every", "time"), ("any", "time"), ("next", "time"),
    ("the", "next", "time"), ("anytime",),
    ("as", "soon", "as"), ("as", "long", "as"), ("the", "moment"), ("the", "minute"), ("the", "instant"),
    ("the", "second"), ("provided", "that"), ("provided",), ("providing",), ("assuming", "that"),
    ("assuming",), ("supposing",), ("suppose",), ("every", "single", "time"), ("should",), ("after",),
), key=len, reverse=True))
COND_MARKERS_FLAT = {m[0] for m in COND_MARKERS if len(m) == 1} | {"time", "case", "moment"}
START_ONLY_MARKERS = {("should",), ("after",), ("suppose",), ("supposing",)}
NEGATING_MARKERS = {("unless",)}

# People: never the subject of a state ("if someone leaves the fridge open").
PEOPLE = {"you", "someone", "somebody", "anyone", "anybody", "everyone", "everybody", "people",
          "i", "we", "user", "resident", "person", "he", "she", "me", "us", "whoever", "child", "visitors"}
# The people of a household ("the kids left the towel on the bed"): people, and who leaves things about
HOUSEHOLD = {"kids", "kid", "children", "son", "daughter", "husband", "wife", "partner", "flatmate", "roommate",
             "housemate", "guests"}
PEOPLE |= HOUSEHOLD

# -- negation --------------------------------------------------------------------------------
NEGATORS = {"not", "never", "no", "nobody", "noone", "nowhere"}
# These negate what follows when followed by a gerund or "to" ("stops calling", "forgets to close").
NEGATING_VERBS = {"stop", "stopped", "stopping", "quit", "quitting", "cease", "ceased", "avoid",
                  "avoided", "refrain", "forget", "forgot", "forgotten", "fail", "failed", "neglect",
                  "neglected", "prevent"}
# Words whose meaning the interpreter cannot represent: an instruction with one is refused.
DANGER = {"until", "till", "except", "excluding", "instead", "rather", "neither", "nor", "without",
          "but", "sometimes", "maybe", "perhaps", "half", "partly", "partially", "slightly", "unless",
          "before", "later", "tomorrow", "yesterday", "whether", "remind", "tell", "ask", "notify",
          "warn", "alert", "report", "count", "twice", "thrice", "night", "nights", "morning",
          "mornings", "evening", "evenings", "afternoon", "tonight", "today", "weekend", "weekends",
          "weekday", "weekdays", "hour", "hours", "minutes", "seconds", "daily", "weekly", "noon",
          "midnight", "monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday",
          "o'clock", "pm", "otherwise", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
          "couple", "few", "several", "breakfast", "lunch", "dinner", "supper", "brunch", "bedtime", "dawn", "dusk",
          "sunset", "sunrise", "awhile", "meanwhile", "anymore", "second", "third", "fourth", "fifth", "firsttime",
          "onceonly", "callfirst", "calllast", "viceversa",
          "notnow", "mondays", "tuesdays", "wednesdays", "thursdays", "fridays", "saturdays", "sundays",
          "nextweek", "january", "february", "april", "june",
          "july", "september", "october", "november", "december", "christmas", "easter", "holiday", "holidays",
          "eventually", "someday", "sometime", "weekly", "monthly", "yearly", "annually", "noneed", "maystay",
          "allbuildings", "cancels", "notdest", "aftercall", "unlessalso", "negnote", "unclearfix", "unclearpick",
          "someonesgoods", "aperson", "besidename", "pastwish", "andtherest", "aposture", "ifalready", "colourname",
          "yeahno", "ignorethat", "staysso", "andit", "jointcall",
          "notsure", "formerly", "lunchtime", "midday", "teatime", "sundown", "nightfall", "summer", "winter",
          "autumn", "nite", "occasionally", "regularly", "periodically", "nightly", "hourly", "goahead", "myself",
          "cookfor", "onfire", "shutdown", "othersorder", "withstate", "tome", "ahabit", "aneighbour", "whoseits",
          "calledto",
          "extrastep"}
# (a count a task cannot say, a meal, a while; a count of orders, "two things: ...", is dropped before)
# The words the substitutions above make of phrases, said back as the user wrote them.
SAID = {"awhile": "for a while", "firsttime": "the first time", "onceonly": "only once",
        "callfirst": "first", "calllast": "last", "viceversa": "vice versa",
        "notnow": "not now", "noneed": "no need", "maystay": "may stay", "notsure": "not sure",
        "allbuildings": "everyone's", "cancels": "calls off", "notdest": "a label that is no destination",
        "aftercall": "after another building", "unlessalso": "unless (inside another condition)",
        "negnote": "'not' in a note of a state", "unclearfix": "a correction of the caller or of the destination",
        "unclearpick": "a correction that could replace more than one thing said before it",
        "someonesgoods": "goods of someone who is no building", "aperson": "a person named by a colour",
        "colourname": "a name with a colour in it, which is no building here",
        "ifalready": "'if it is already ...' after an order: what to do instead",
        "aposture": "how a thing lies ('on its side')", "andtherest": "and the rest (which?)",
        "pastwish": "what was, or should have been, done before",
        "besidename": "a second building said beside the destination, with no word of correction", "yeahno": "yeah no",
        "ignorethat": "ignore that ...", "staysso": "'stays' said of a second thing", "andit": "'and it' at the end",
        "jointcall": "calling at the same time",
        "formerly": "used to", "partly": "part of", "nextweek": "a week, month or year",
        "goahead": "my go-ahead", "myself": "I will do it",
        "cookfor": "make someone food or drink", "onfire": "on fire",
        "shutdown": "a building shut or not answering, which this world does not observe",
        "othersorder": "an order spoken to someone other than the robot",
        "withstate": "how someone likes things to be, which asks for nothing",
        "tome": "a thing brought to a person, whom this world does not know",
        "ahabit": "what someone usually does, which asks for nothing",
        "aneighbour": "a building named by the one beside it, which this world does not tell",
        "whoseits": "'its' after two buildings that call together: whose goods",
        "calledto": "a call made to a building or by the writer, where this world sees only the calls a building makes",
        "extrastep": "a step after the delivery that no skill does"}
# Words of a label that judge what follows it ("Avoid:", "Not allowed:"): the label is never dropped.
JUDGING = {"avoid", "wrong", "bad", "allowed", "forbidden", "banned", "prohibited", "stop", "except", "dont"}
# In a condition "unless" is a marker and "asks for a pickup" a call; in an action "ask" is an
# action no skill does.
DANGER_IN_CONDITION = DANGER - {"unless", "ask"}

# -- actions ---------------------------------------------------------------------------------
# Verbs that open an action (base form, as in an imperative): used to find where an action
# starts and to tell an instruction from a statement.
ACTION_VERBS = {
    "put", "place", "set", "lay", "leave", "keep", "store", "stash", "stow", "hang", "move", "bring",
    "take", "carry", "return", "drop", "get", "fetch", "grab", "pick", "collect", "load", "unload",
    "deliver", "haul", "ship", "transport", "ferry", "send", "drive", "tidy", "clean", "clear",
    "turn", "switch", "flip", "power", "boot", "start", "stop", "shut", "close", "open", "reopen",
    "activate", "deactivate", "enable", "disable", "kill", "make", "ensure", "have", "let", "allow",
    "go", "swing", "head", "come", "run", "hurry", "rush", "call", "ignore", "wait", "watch", "paint", "feed",
    "do", "give", "serve", "answer", "handle", "relocate", "transfer", "unplug", "plug", "crank",
    "fire", "restart", "toggle", "check", "see", "shelve", "file", "park", "stay", "remain", "try",
    "remember", "always", "never", "please", "shift", "convey", "lug", "cart", "tow",
    "push", "pull", "throw", "toss", "hand", "dispatch", "forward", "courier", "offload", "deposit",
    "mute", "silence", "light", "wake", "unlock", "lock", "seal", "prop", "fix", "use", "empty",
    "fill", "wash", "dry", "cook", "heat", "visit", "travel", "proceed", "navigate", "pass",
    "respond", "attend", "pickup", "stack", "arrange", "organise", "organize", "position",
    "bear", "disregard", "skip", "forget", "quit", "avoid", "refrain",
}
# What a household robot is asked to do that no skill of it does ("wash the mug", "the towel needs
# ironing", "the plate should be rinsed"): it moves things and sets devices, nothing more. A tuple, so
# that the speller does not learn these words and correct into them ("charger" is no slip of "charge").
HOME_LACKS = ("wash", "rinse", "clean", "scrub", "wipe", "dust", "polish", "dry", "fold", "iron", "fix", "repair",
              "cook", "heat", "reheat", "warm", "fill", "refill", "empty", "charge", "recharge", "feed", "water",
              "paint", "eat", "drink", "read", "cut", "peel", "slice", "hoover", "vacuum", "mop", "sweep", "sanitise",
              "sanitize", "disinfect", "launder", "sew", "mend")
HOME_LACKS_ADJ = ("clean", "dry", "empty", "warm")  # also words of how a thing is ("clean towels")
MODALS = {"should", "must", "need", "needs", "ought", "shall", "has", "have", "want", "wants",
          "like", "prefer", "belong", "belongs", "go", "goes", "stay", "stays", "remain", "remains",
          "always", "never", "ensure", "sure", "keep", "kept"}
# Words of a label that takes back, or only shows, what follows it ("Cancelled:", "Example:", "Note to self:")
VOID_LABELS = {"cancelled", "canceled", "example", "examples", "draft", "expired", "hypothetically",
               "hypothetical", "done", "sample", "old", "obsolete", "void", "ignore", "ignored", "self", "scrapped",
               "rejected", "wrong",
               "test", "testing", "idea", "ideas", "proposal", "proposed", "optional", "previous", "former", "archived",
               "deprecated", "outdated", "discussion", "suggestion", "suggested", "maybe", "possibly", "fyi", "history",
               "past", "last", "next", "future", "someday", "eventually", "later", "temporary", "until", "for"}
# Leading words that carry no content ("please", "go and", "remember to", "could you").
LEAD_FILLERS = (
    ("please",), ("kindly",), ("then",), ("also",), ("and",), ("so",), ("just",), ("now",),
    ("go", "and"), ("come", "and"), ("try", "to"), ("try", "and"), ("remember", "to"),
    ("be", "sure", "to"), ("make", "sure", "to"), ("make", "sure", "you"), ("you", "should"),
    ("you", "must"), ("you", "need", "to"), ("you", "have", "to"), ("you", "will"), ("could", "you"),
    ("can", "you"), ("would", "you"), ("will", "you"), ("i", "want", "you", "to"),
    ("i", "would", "like", "you", "to"), ("go", "ahead", "and"), ("immediately",), ("quickly",),
    ("right", "away"), ("always",), ("ok",), ("okay",), ("oh",), ("hey",), ("well",), ("first",),
    ("simply",), ("promptly",), ("definitely",), ("also", "please"), ("anyway",), ("anyways",), ("anyhow",),
    ("yeah",), ("yep",), ("yup",), ("yes",),
)
# A purpose after the action ("... to sterilize them", "... for preheat") carries no task.
PURPOSE = {"to", "for", "so"}

# State-setting particles: (verb, particle) -> value name. Particles "on"/"off" work after
# any verb; "up"/"down" only after these verbs.
UP_VERBS = {"power", "boot", "fire", "start", "crank", "light", "wake"}
DOWN_VERBS = {"power", "shut", "close", "wind", "shutting"}
# Verbs whose own meaning is a state value (weaker than an explicit adjective or particle).
VERB_VALUES = {"open": "open", "reopen": "open", "unlock": "open", "close": "closed", "shut": "closed",
               "seal": "closed", "activate": "on", "enable": "on", "start": "on", "boot": "on",
               "restart": "on", "deactivate": "off", "disable": "off", "stop": "off"}
# Synonyms keyed by the state value they name, used for whichever of these values a world has.
VALUE_SYNONYMS = {
    "on": {"on", "running", "active", "activated", "enabled", "operating", "playing", "powered"},
    "off": {"off", "deactivated", "disabled", "unplugged"},
    "open": {"open", "opened", "opens", "opening", "ajar", "unlocked", "reopen", "reopened", "unshut"},
    "closed": {"closed", "close", "closes", "closing", "shut", "shuts", "shutting", "sealed"},
    "calling": {"calling", "call", "calls", "called", "ring", "rings", "ringing", "rang", "rung",
                "phone", "phones", "phoning", "phoned", "request", "requests", "requesting",
                "requested", "pickup", "pickups", "summon", "summons", "summoning", "summoned",
                "signal", "signals", "signalling", "signaling", "signaled", "signalled", "ping",
                "pings", "pinging", "pinged", "buzz", "buzzes", "buzzing", "buzzed", "order", "orders",
                "ordering", "ordered", "collection", "shout", "shouts", "holler", "hollers", "flag", "flags",
                "flagged", "flagging", "bell", "text", "texts", "texted", "texting", "message", "messages",
                "messaged", "messaging", "beep", "beeps", "beeped", "beeping"},
    "idle": {"idle", "quiet", "inactive"},
}
# A state value's opposite for the canonical sentences of suggestions.
CALL_VALUE_WORDS = VALUE_SYNONYMS["calling"]
# "needs a pickup", "is waiting for a driver": a call in words of service.
SERVICE_NOUNS = {"pickup", "driver", "truck", "van", "courier", "vehicle", "collection", "ride",
                 "visit", "service", "delivery", "car", "lorry", "picked", "collected", "fetched",
                 "collecting", "pick"}
SERVICE_VERBS = {"need", "needs", "needed", "want", "wants", "wanted", "ask", "asks", "asking", "asked",
                 "wait", "waits", "waiting", "await", "awaits", "awaiting", "expect", "expects",
                 "expecting", "has", "have", "had", "send", "sends", "sent", "sending"}
WAITING = {"waiting", "ready", "pending", "available", "awaiting"}

# Prepositions before a place.
TO_PREPS = {"to", "into", "onto", "towards", "toward", "unto"}
AT_PREPS = {"at", "in", "inside", "on", "within"}
# Places relative to another ("next to the sink"): no world here can say them.
NEAR_WORDS = {"next", "near", "nearby", "beside", "besides", "behind", "under", "underneath", "beneath",
              "below", "above", "between", "outside", "by", "around", "opposite", "past",
              "beyond", "across", "along", "away", "out"}
# Verbs after which "on"/"off" is a particle even before a place ("switch off the stove").
PARTICLE_VERBS = {"turn", "switch", "flip", "power", "click", "shut", "crank", "fire", "boot", "cut",
                  "knock", "flick", "toggle"}
PREP_SKIP = {"the", "a", "an", "your", "my", "our", "its", "their", "his", "her", "top", "of", "over",
             "back", "off", "down", "up", "right", "straight", "directly", "all", "way", "this", "that",
             "same", "nearest", "next", "front", "side"}
# Putting something back where it belongs.
HOME_WORDS = {"back", "away", "belongs", "belong"}
HOME_VERBS = {"return", "tidy", "shelve"}
# Words that ask for no action at all.
NO_ACTION = {"ignore", "ignored", "disregard", "nothing", "alone", "wait", "skip", "mind", "bother",
             "nevermind"}
# Words for the thing carried in a delivery world (the world's own word for its goods is added).
CARGO_NOUNS = {"good", "goods", "cargo", "package", "parcel", "shipment", "freight", "item", "stuff",
               "box", "boxe", "crate", "consignment", "merchandise", "product", "thing", "article", "gear", "junk",
               "pallet", "carton", "sack"}
# Nouns after a place name that name the place itself ("the green building", "the red shop").
PLACE_NOUNS = {"building", "house", "shop", "store", "warehouse", "depot", "site", "office", "place",
               "location", "customer", "client", "spot", "station", "one", "block", "tower", "hall",
               "centre", "center", "facility", "point", "stop", "address", "premise", "destination"}
# Colour words: in a world of coloured buildings, one that names no building is an unknown building
# ("when pink calls": there is no pink building), not a word to skip.
COLOURS = {"red", "blue", "green", "yellow", "orange", "purple", "black", "white", "pink", "brown", "grey",
           "gray", "silver", "gold", "golden", "violet", "indigo", "cyan", "magenta", "teal", "navy", "maroon",
           "beige", "turquoise", "lime", "olive", "crimson", "scarlet", "lilac", "lavender", "tan", "cream",
           "ivory", "amber", "aqua", "burgundy", "mauve", "peach", "salmon", "khaki", "bronze", "copper",
           "emerald", "ruby", "sapphire", "coral", "fuchsia", "charcoal", "azure", "ochre", "rose"}
# Verbs of moving a thing: with a building as their object they would move the building.
MOVE_VERBS = {"bring", "take", "move", "carry", "haul", "drive", "transport", "ferry", "relocate",
              "transfer", "put", "place", "push", "pull", "tow", "shift", "lug", "cart", "convey",
              "get", "fetch", "drag"}
# Verbs that name a delivery on their own ("deliver to the red building").
DELIVER_VERBS = {"deliver", "ship", "dispatch", "courier", "forward", "send", "transport", "ferry"}
PICK_VERBS = {"pick", "collect", "load", "fetch", "grab", "get", "retrieve", "gather"}
DROP_VERBS = {"drop", "unload", "leave", "deliver", "put", "place", "offload", "deposit", "set",
              "unpack", "hand"}
# Moving the agent itself: not a task in a world whose goals are about things.
GO_VERBS = {"go", "swing", "drive", "head", "travel", "come", "hurry", "rush", "proceed", "navigate", "visit",
            "return", "run", "stop", "park", "wait"}
PRONOUNS = {"it", "they", "them", "its", "their", "itself", "themselves", "those", "these", "one"}
POSSESSIVE_PRONOUNS = {"its", "their", "his", "her"}
DETERMINERS = {"the", "a", "an", "any", "every", "each", "all", "some", "your", "my", "our", "this",
               "that", "these", "those", "either", "both"}
# Words that say "this is good" or "this is bad" before a condition ("It is good ... if ...").
GOOD_WORDS = {"good", "best", "better", "nice", "great", "important", "helpful", "useful", "ideal",
              "preferable", "fine", "wise", "right", "like", "prefer", "love", "appreciate", "want"}
BAD_WORDS = {"bad", "worse", "worst", "annoying", "terrible", "awful", "hate", "dislike", "wrong",
             "dangerous", "unsafe", "annoy", "annoys", "bother", "bothers"}
COPULAS = {"is", "are", "was", "were", "be", "been", "being", "stay", "stays", "stayed", "remain",
           "remains", "remained", "left", "get", "gets", "got", "seem", "seems", "look", "looks",
           "kept", "keeps", "'s", "become", "becomes", "still", "always", "found", "sits",
           "sit", "lie", "lies", "lying", "sitting", "standing", "stands"}

# -- the words people use for things -----------------------------------------------------------
# Everyday names (British and American, brand-free) and near hypernyms for the kinds of thing a
# household world has, keyed by the entity name a world uses; a world's own aliases come first,
# and an entry counts only where the world has that entity. A hypernym is listed only where the
# kind has a single member in the worlds here ("fruit": the apple); one that could mean several
# things ("machine", "appliance", "device") is left out, so that it stays unknown and is refused.
ENTITY_SYNONYMS = {
    "tv": ("telly", "tele", "telie", "television set", "tv set", "telly set", "flatscreen", "idiot box",
           "gogglebox", "goggle box", "boob tube"),
    "stove": ("cooker", "hob", "cooktop", "stovetop", "oven", "range"),
    "cellphone": ("mobile", "mobile phone", "cell phone", "cell", "smartphone", "smart phone", "handset",
                  "phone", "iphone", "telephone", "handphone", "hand phone"),
    "computer": ("laptop", "desktop", "pc", "notebook computer", "desktop computer", "laptop computer", "mac",
                 "workstation", "lappy", "lappie", "lapi"),
    "fridge": ("refrigerator", "icebox", "fridge freezer", "fridgefreezer", "ice box", "frig", "frige"),
    "remotecontrol": ("remote", "clicker", "zapper", "remote control", "tv remote", "controller", "doofer",
                      "doofah"),
    "sofa": ("couch", "settee", "sofa bed", "loveseat", "divan"),
    "bookshelf": ("bookcase", "book shelf", "book case", "shelf", "bookshelves"),
    "sink": ("washbasin", "basin", "wash basin", "kitchen sink"),
    "alarmclock": ("alarm", "alarm clock", "clock", "alarm thing"),
    "mug": ("cup", "coffee cup", "coffee mug", "teacup", "tea cup", "mugs", "cups", "beaker", "cuppa"),
    "apple": ("fruit", "granny smith",),
    "closet": ("wardrobe", "armoire", "clothes cupboard", "almirah", "almira", "almari"),
    "cabinet": ("cupboard", "kitchen cupboard", "kitchen cabinet"),
    "washingmachine": ("washer", "washing machine", "washer machine", "laundry machine", "washer door"),
    "dishwasher": ("dish washer", "dishwashing machine"),
    "microwave": ("microwave oven", "micro", "nuker"),
    "coffeetable": ("coffee table", "side table", "lounge table", "centre table", "center table"),
    "kitchentable": ("kitchen table", "dining table"),
    "towel": ("bath towel", "hand towel"),
    "paper": ("newspaper", "paper sheet", "sheet of paper"),
    "plate": ("dinner plate", "dish", "dishes"),
    "radio": ("wireless", "radio set", "stereo"),
    "book": ("novel", "paperback", "hardback"),
    "desk": ("writing desk", "work desk", "computer desk", "study table", "study desk", "writing table"),
    "bed": ("bunk",),
}
# States said of one kind of thing only: an alarm "goes off" when it rings, a radio "blares".
ENTITY_STATE_WORDS = {"alarmclock"}  # "goes off": rings
# Verbs whose meaning is a state value, beyond VERB_VALUES (weak: an explicit particle wins).
STATE_VERBS = {"kill": "off", "silence": "off", "mute": "off", "hush": "off", "quiet": "off",
               "quieten": "off", "ignite": "on", "unplug": "off"}
VERB_VALUES.update(STATE_VERBS)
ACTION_VERBS.update(STATE_VERBS)
# A thing that sounds is on, in a world where nothing calls ("the alarm is ringing").
SOUND_WORDS = {"ringing", "rings", "ring", "rang", "beeping", "beeps", "buzzing", "buzzes", "sounding",
               "blaring", "blares", "blasting", "going", "playing"}
# Verbs people use for putting a thing somewhere ("pop the cup back in the cupboard").
PUT_VERBS = {"pop", "stick", "tuck", "shove", "chuck", "bung", "plonk", "slide", "sling", "slip", "stuff", "yeet",
             "lay", "park", "stow", "shuttle", "whisk", "ferry", "cart", "lug", "hang", "set"}
ACTION_VERBS.update(PUT_VERBS)
DROP_VERBS.update(PUT_VERBS - MOVE_VERBS)
ACTION_VERBS.update({"flick", "pop", "shuttle"})
# Function words and everyday words that spelling correction should know (never corrected, and
# candidates for a misspelt word).
COMMON_WORDS = {"former", "latter",
                "the", "a", "an", "and", "or", "if", "when", "whenever", "it", "its", "is", "are", "to",
                "in", "on", "off", "of", "at", "from", "into", "onto", "with", "there", "then", "this",
                "that", "these", "those", "them", "they", "their", "each", "time", "every", "any",
                "been", "left", "lying", "sitting", "put", "back", "please", "goods", "building",
                "calls", "call", "take", "bring", "deliver", "turn", "switch", "close", "open", "shut",
                "closed", "whenver", "drive", "once", "should", "would", "could", "you", "your", "my",
                "our", "again", "also", "too", "same", "other", "one", "does", "do", "did", "has",
                "have", "had", "be", "not", "no", "never", "always", "still", "keep", "make", "sure",
                "goes", "go", "up", "down", "over", "out", "away", "here", "where", "what", "which", "thank",
                "thanks", "much", "mate", "because", "since", "cause", "as", "two", "three", "seven", "ten",
                "couple", "few", "things", "read", "reads", "reading", "ran", "run"}
COMMON_WORDS.discard("whenver")
# The agent's own perception: a condition in these words says no more than "wherever it is" ("if
# you find a towel, put it in the washer"), so it is read as the goal's default condition.
PERCEPTION = {"find", "finds", "found", "notice", "notices", "noticed", "see", "sees", "seen", "saw", "spot",
              "spots", "spotted", "discover", "discovers", "encounter", "come", "across", "visible", "lying",
              "around", "somewhere", "else", "other", "than", "anywhere", "left", "out", "about", "ends", "end",
              # out of place: what the goal's default condition says ("a book somewhere unorganized")
              "unorganized", "unorganised", "disorganized", "disorganised", "untidy", "messy", "misplaced",
              "scattered", "astray", "loose", "stray", "lost"}


def _in_condition(m: re.Match) -> bool:
    """Whether a match stands in a condition still open ("if the fridge is open no the closet ..."),
    where a correction could be of the condition or of the order."""
    before = re.split(r"[.!?;,]", m.string[:m.start()])[-1].split()
    return bool(before) and before[0] in {"if", "when", "whenever", "once", "while", "unless", "after"} and \
        not any(w in ACTION_VERBS and w not in VERB_VALUES for w in before[1:])


# What takes back an order by its subject's name ("forget the fridge", "scrap the black one")
TAKE_BACK = ("forget about", "forget", "scratch", "scrap", "skip", "cancel", "ditch", "never mind about", "never mind",
             "nevermind", "strike", "cross off", "cross out")
# "it's been", "they were" ...: how a run-on reason begins
_IT_WAS = r"(?:its|it 's|it is|it has|it was|they have|they were|they are|they 've)"
_RUN_ON_AFTER = {"if", "when", "whenever", "once", "until", "till", "because", "since", "as", "cause", "so", "that",
                 "and", "but", "or", "unless", "while", "after", "before", "cos", "coz", "cuz", "where", "whether"}


def _run_on(m: re.Match) -> str:
    """'close the closet door its been open all day': a reason run on after an order with no stop,
    given its comma (else the order's 'open' would be read as its goal)."""
    after = re.split(r"[.!?;]", m.string[m.end():])[0]
    if not _after_an_order(m) or re.search(r",|\b(?:and|then|but|so|or|also)\b", after):
        return m.group(0)  # (an order after the reason: "close the fridge it is open and turn off the tv")
    return ", "


def _after_an_order(m: re.Match) -> bool:
    """Whether what a run-on reason follows is an order with no condition or 'because' before it."""
    before = re.split(r"[.!?;,]", m.string[:m.start()])[-1].split()
    return bool(before) and before[-1] not in _RUN_ON_AFTER | {"sure", "check"} and not any(
        w in _RUN_ON_AFTER - {"and", "but", "or", "so"} for w in before) and any(w in ACTION_VERBS for w in before)


def _described(m: re.Match) -> str:
    """'Note: red's the one on the corner, not purple.': a sentence that only tells a building
    apart asks nothing and goes; one that could ask ('red is the one to deliver to') stays."""
    said = m.group(0).split()
    if any(w in ACTION_VERBS or w in ("to", "should", "must", "goes", "go", "gets", "when", "whenever", "if", "only",
                                      "not", "never", "calls", "calling", "call") for w in said[3:]) and not (
            said[-2:-1] == ["not"] or "not" in said and said.index("not") >= len(said) - 4):
        return m.group(0)
    return m.group(1) + " "


def _run_on_then(m: re.Match) -> str:
    """'close the fridge it is open and turn off the tv': the reason run on, then a new order."""
    return ", " + m.group(1) + ". " + m.group(2) + " " if _after_an_order(m) else m.group(0)


def _then_after_please(m: re.Match) -> str:
    """'tv on please, then close the closet': two orders ('please' ends the first), not a
    condition and its order; left alone inside a condition."""
    before = re.split(r"[.!?;]", m.string[:m.start()])[-1].split()
    if any(w in ("if", "when", "whenever", "once", "while", "unless", "after", "until", "till") for w in before):
        return m.group(0)
    return m.group(1) + ". then"


def _blocked(m: re.Match) -> str:
    """'... to blue. Blue's bay is blocked, so make it white instead.': a correction of the last
    destination, when the building said to be blocked is that destination; else left as said."""
    said = re.findall(r"\b(?:to|at|into) (?:the )?(\w+)", m.string[:m.start()])
    if m.group(3) in ("their", "its", "the") or said and said[-1] == m.group(3):
        return m.group(1) + "actually make that " + m.group(4)
    return m.group(0)


# "when blue calls, blue goods to red": a colour before goods is the building's (appended here, after the
# other rewrites, because COLOURS is defined below them)
_SUBS = _SUBS + ((r"\b(" + "|".join(sorted(COLOURS)) + r") (goods|stuff|parcels|cargo|freight|load|things)\b",
                  r"\1's \2"),
                 # speech-to-text: "bring their stuff two orange", "when the white won calls"
                 (r"\b(goods|stuff|cargo|things|parcels|it|them|load|over|back|straight|down|junk) (?:two|too) "
                  r"(?=(?:the )?(?:" + "|".join(sorted(COLOURS)) + r")\b)", r"\1 to "),
                 (r"\b(the (?:" + "|".join(sorted(COLOURS)) + r")) won\b", r"\1 one"),
                 # what a task cannot say: no need, a permission, a stretch of time, a delay, a part of the goods
                 (r"\b(?:there is |there 's )?no need(?: (?:to|for|in))?\b|\bno (?:point|reason) (?:to|for|in)\b|"
                  r"\b(?:you )?(?:do not|will not) "
                  r"(?:have|need) to\b|\bneed not\b|\bneedn\b|\b(?:do not|never) bother\b|\b(?:do not|never) worry "
                  r"about\b|\bnot (?:necessary|needed|required)\b|\b(?:do not|does not|will not) need\b", " noneed "),
                 (r"\b(?:can|could|may|might) (?:stay|remain|be left|sit|keep)\b|"
                  r"\b(?:is|are) (?:allowed|permitted|free|"
                  r"ok|okay|fine) to\b|\b(?:do not|would not) mind\b|\bhappy for\b", " maystay "),
                 (r"\bthat is (?:all|it|everything) for now\b", " "),  # a sign-off
                 (r"\b(?:next|this|every|each|in a|within a|for a|by the end of the|the end of the|once a|twice a) "
                  r"(?:week|month|year|fortnight)\b|\b(?:next|this|every) (?:few )?(?:weeks|months|years)\b|"
                  r"\bin (?:a few |two |three |some )?(?:weeks|months|years)\b", " nextweek "),
                 (r"\bprobably(?=\s*(?:[.!?;]|$))|,\s*probably\b|\b(?:should|must|can|could) probably\b", " maybe "),
                 (r"\bfor (?:a|one) (?:sec|secs|second|bit|tick|jiffy|min|mo)\b|\bfor now\b|\bfor the time being\b|"
                  r"\b(?:briefly|temporarily|momentarily)\b", " awhile "),
                 (r"\bin (?:a|one) (?:sec|second|minute|min|moment|mo|bit|tick|jiffy|while)\b|\b(?:shortly|soonish)\b|"
                  r"(?<!the )\blatter\b|"
                  r"\bafter (?:school|work|class|practice|dinner|lunch|"
                  r"breakfast|i (?:get|come) (?:back|home))\b|\bby the time\b|\b(?:right|soon|just|shortly|straight|"
                  r"immediately) after\b", " later "),
                 (r"\b(?:now and then|from time to time|every now and again|one more time|once more)\b", " sometimes "),
                 (r"\b(?:some|part|most|one|a few|several|many|none) of (?:its|their|the|his|her|\w+ 's)\b",
                  " partly "),
                 (r"\bused to\b", " formerly "), (r"\blast time\b", " formerly "),
                 # a go-ahead of the writer's, which the world cannot observe
                 (r"\b(?:after|once|when|whenever|as soon as) (?:i|we) (?:confirm|approve|give the word|give the go|"
                  r"signal|nod|okay it|ok it|say go)\b|\bon my (?:signal|say so|say|word|command|go|mark|cue)\b|"
                  r"\b(?:wait for|until|till) (?:my|the|our) (?:go ahead|go|signal|ok|okay|word|say so|cue|approval)\b|"
                  r"\b(?:check|confirm|double check|clear it|run it by) (?:with|by) (?:me|us)\b|"
                  r"\blet (?:me|us) know (?:first|before)\b|\b(?:ping|ask|text|call|tell) (?:me|us) (?:first|before)\b|"
                  r"\bafter (?:asking|checking with) "
                  r"(?:me|us)\b", " goahead "),
                 # cooking for someone: a skill no robot here has
                 (r"\b(?:make|brew|prepare|fix|whip up|cook|pour) (?:me|us|him|her|them|myself|yourself) "
                  r"(?:a |an |some |"
                  r"the )?(?=\w)", " cookfor "),
                 # what the writer will do themself: no order for the robot
                 (r"(^|[.!?,;]\s*|\band |\bbut )let (?:me|us) (?=(?:close|open|turn|switch|put|take|get|do|handle|"
                  r"deal|move|bring|deliver|shut)\b)", r"\1 myself "),
                 (r"\b(?:i|we) (?:will|am going to|are going to|shall|can) "
                  r"(?:get|do|handle|take care of|deal with|sort|"
                  r"grab|sort out) (?:it|that|this|them)\b", " myself "),
                 (r"\bthrow(?:s|ing|n)? (?:\w+ ){0,3}?(?:away|out)\b|\bthrow (?:away|out)\b", " bin "),
                 (r"\b(?:back )?where (?:you|i|we|they|someone|somebody) (?:found|left|got|had|put) (?:it|them)\b|"
                  r"\b(?:back )?where (?:it|they|the \w+|my \w+|your \w+) (?:was|were|used to be|had been|came from|"
                  r"come from|comes from)\b",
                  " formerly "),
                 # other names of the caller and its goods, of the washing machine, of "do the same"
                 (r"\bthe (?:caller|calling (?:building|one|place)|building calling|one calling)\s*'s\b", "its"),
                 (r"\b(?:on|upon|with|at) (?=when there is a call\b)", " "),  # "on a pickup request from yellow"
                 (r"\bthe (goods|stuff|parcels|cargo|freight|things|packages|boxes) (?:belonging to|that belongs? to|"
                  r"which belongs? to|owned by) (?:the )?(" + "|".join(sorted(COLOURS)) + r")(?= building\b| one\b|"
                  r" place\b|\s*[,.;!?]| (?:go|goes|must|should|need|needs|are|is|to|get|gets|have|has)\b|\s*$)",
                  r"\2's \1"),
                 # a wish about what is past ("you should have turned it off", "I wish you had closed it"),
                 # and what someone says the robot did ("Mum says you put the mug in the sink")
                 (r"\b(?:should|shouldn't|could|couldn't|would|wouldn't|must|might|ought to)(?: not)? have "
                  r"(?!to\b|got to\b)(?=\w+)", " pastwish "),
                 (r"\b(?:wish|wished|if only) (?:you|u|that you) had\b", " pastwish "),
                 (r"\b(?:went|were taken|got taken|was taken|were delivered|got delivered|was delivered|were sent|"
                  r"got sent|was sent|were dropped off|got dropped off|was dropped off) (?=to\b|at\b)", " pastwish "),
                 (r"\b(?:says|said|claims|claimed|thinks|thought|reckons|told me|tells me|mentioned|swears) (?:that )?"
                  r"(?:you|u) (?=(?:put|left|placed|moved|took|closed|opened|turned|switched|shut|set|dropped|"
                  r"brought|delivered|already)\b)", " pastwish "),
                 (r"\b(?:and|or|,) (?:everything else|anything else|all the rest|the rest|the like|so on|so forth|"
                  r"stuff like that|things like that|whatever else|all that|all the others|the others)\b|\betc\b",
                  " andtherest "),  # "turn off the tv and everything else": what else?
                 (r"\bon (?:its|their|his|her) (?:side|sides|back|front|head|end|face)\b", " aposture "),
                 (r"(?:\band |[.;!] |[,;] (?:and )?)if (?:it|that|they|this) (?:'s|is|are|was|were|'re) ?(?:not|n't)"
                  r"(?=\s*[,;.!?])|(?:\band |[.;!] |[,;] (?:and )?)if (?:it|that|they|this) "
                  r"(?:is|are|was|were|does|do)n't(?=\s*[,;.!?])", " ifalready "),  # "...; if it's not, ...": otherwise
                 (r"(?:\band |[.;!] |, (?:and )?)if (?:it|that|they|this) ?(?:'s|is|are|was|were|'re)? already\b",
                  " ifalready "),  # "turn off the tv, and if it's already off, ...": what to do instead
                 # "turn the radio on its side": how a thing lies, no switching on
                 # names that only have a colour in them ("Orange County", "the green grocer"): no building
                 (r"\b(?:the )?(?:orange county|green ?grocers?|orange juice|red cross|black friday|"
                  r"yellow pages|green party|red sea|black sea|blue cross|green belt|white pages)\b", " colourname "),
                 # what a call says that takes the pickup back ("when red calls to cancel")
                 (r"\b(call|calls|ring|rings|phone|phones) (?:to cancel|asking (?:us |you |me )?not to|to say "
                  r"(?:its|their|the|his|her) (?:goods|stuff|parcels|things|order) (?:are not|is not|will not|won 't)|"
                  r"to call off)\b",
                  " cancels "),
                 (r"\b(?:will not|wont) be (?:needed|necessary|required)\b", " noneed "),
                 (r"\bor (?:something|whatever|something like that|so)\b(?=\s*[,.;!?]|\s*$)", " notsure "),
                 # someone's wish the robot is told to set aside ("ignore my daughter's request to ...")
                 (r"\b(?:ignore|disregard|never ?mind|forget about) (?:my |the |our |your )?\w+ ?(?:'s )?(?:request|"
                  r"requests|wish|wishes|order|orders|instructions?|message|note|asking|demand|demands)\b|"
                  r"\b(?:do not|never) listen to\b|\b(?:ignore|never ?mind|disregard) \w+ ,? who\b", " ignorethat "),
                 (r"\b(?:mrs|mr|ms|miss|mister|missus|dr|doctor|lady|sir|lord|madam|snow|agent|uncle|aunt|auntie|"
                  r"granny|grandma|grandpa|nan|nana|professor|prof|captain|colonel|old man|old lady|little)\.? (?:"
                  + "|".join(sorted(COLOURS)) + r")\b", " aperson "),  # "when Mrs White calls": a person, no building
                 (r"\b(?:belonging to|that belongs? to|which belongs? to|owned by) (?!the )(?!(?:"
                  + "|".join(sorted(COLOURS)) + r")\b)\w+", " someonesgoods "),  # "goods belonging to Sam": whose?
                 (r"\b(towels?\b[^.!?;]*?\b(?:in|into)) the (?:wash|laundry)\b"
                  r"(?!\s+\w*(?:bin|basket|room|pile|bag|hamper))",
                  r"\1 the washing machine"),  # "chuck the towel in the wash"
                 (r"\btreat (the )?(\w+)( building| one)? the same(?: way)?\b", r"do the same for \1\2\3"),
                 (r"\bper ?pull\b", "purple"),  # what speech-to-text hears
                 # a slip of "goods"
                 (r"\b(their|there|thier|ther|thir|its|it 's|the|his|her|our|your|\w+ 's) gods\b", r"\1 goods"),
                 (r"\b(?:the )?(goods|stuff|parcels|cargo|freight|things) (?:collected|picked up|coming|fetched) from "
                  r"(?:the )?(" + "|".join(sorted(COLOURS)) + r")(?: building)?\b", r"\2 's \1"),
                 (r"((?<=[.!?])\s*)(?:note\s*:?\s*|fyi\s*:?\s*|btw\s*:?\s*|just so you know\s*,?\s*)?(?:the )?(?:"
                  + "|".join(sorted(COLOURS)) + r")(?: building)?(?: 's| is) the (?:\w+ )?(?:one|building|place)"
                  r"(?= (?:on|by|near|next|at|behind|across|opposite|with|beside|past|up|down|round|around)\b)"
                  r"[^.!?]*(?:[.!?]|$)", _described),
                 (r"(^|[.!?;,]\s*)(?:and |also |and also )?(?:the )?(" + "|".join(sorted(COLOURS)) +
                  r")(?: building| one)?"
                  r",? (?:the )?same(?: thing| way)?(?: please)?(?=\s*(?:[.!?;]|$))", r"\1do the same for \2"),
                 (r"\b(please|pls|plz)\s*,?\s*(?:and\s+)?then\b", _then_after_please),
                 (r"(?<=[a-z])\s+(" + _IT_WAS + r" (?:been|left|"
                  r"still|always|just|sat|sitting|lying|on|off|open|closed|shut|dirty|empty|full)(?: [a-z]+){0,4}?)"
                  r"\s+(and|then|and then)\s+(?=(?:close|open|turn|switch|put|take|bring|shut|move|pop|place|stick|"
                  r"grab|carry|deliver|drop|pick|leave|keep|make|get|unplug)\b)", _run_on_then),
                 (r"(?<=[a-z])\s+(?=" + _IT_WAS + r" (?:been|left|"
                  r"still|always|just|sat|sitting|lying|stood|standing|on|off|open|closed|shut|dirty|empty|full)\b)",
                  _run_on),
                 # a radio's "Blue's on the line.": the building calls
                 (r"\b(?:the )?(" + "|".join(sorted(COLOURS)) + r")(?: building| shop| place| site| depot)?(?: 's| is"
                  r"| are) on the (?:line|phone|radio|blower)\b", r"\1 is calling"),
                 # "if red or blue calls, take their goods to green and white respectively": one by one
                 (r"\b(when|whenever|if|once) (?:the )?(" + "|".join(sorted(COLOURS)) + r")(?: building)? (?:or|and) "
                  r"(?:the )?(" + "|".join(sorted(COLOURS)) + r")(?: building)? (?:calls?|rings?|phones?)\s*,?\s*"
                  r"(take|bring|deliver|send|carry|haul|move|drop|run) (?:their|its|the) (goods|stuff|parcels|cargo|"
                  r"freight|things|packages|boxes) (?:to|at) (?:the )?(\w+)(?: building)? and (?:the )?(\w+)"
                  r"(?: building)?,? respectively\b",
                  r"\1 \2 calls, \4 its \5 to \6, and \1 \3 calls, \4 its \5 to \7"),
                 # a retraction or a correction said with no stop before it ("turn off the tv never mind",
                 # "close the fridge i mean the closet"): the stop or the comma it goes with
                 (r"(?<=\w)(?<!\bnot)(?<!\bto)(?<!\bdo)\s*[,(\-\u2013\u2014]?\s*(?=\b(?:never ?mind|forget (?:it|that|"
                  r"about it|all that)|scratch that|cancel that|just kidding|only joking|just joking|kidding|jk|"
                  r"wait no|actually no|actually (?:do not|dont)|no wait (?:do not|dont)|not really|disregard that|"
                  r"ignore that)\b\s*(?:[.!?,;)]|$))", ". "),
                 (r"(?<=\w)\s+(?:wait no|actually no|no wait|oh wait)\s+(?=(?:close|open|turn|switch|put|take|bring|"
                  r"shut|move|deliver|drop|the|to)\b)", ", no wait, "),  # "close the fridge wait no close the closet"
                 # "..., no wait, the tv turn on the tv": the name said first, then the order again in full
                 (r"\b((?:no,? wait|wait,? no|no|sorry|actually|i mean)),?\s+(?:the|my|your) ([a-z]+(?: [a-z]+)?)\s+"
                  r"(?=(?:close|open|turn|switch|put|take|bring|shut|move|pop|stick)\b[^.!?;]*\b\2\b)", r"\1, "),
                 (r"(?<=\w)(?<!\bis)(?<!\bare)(?<!\bwas)(?<!'s)(?<!\bor)(?<!\band)(?<!\bif)(?<!\bsay)"
                  r"(?<!\bto)(?<!\bat)(?<!\bin)(?<!\bon)(?<!\binto)(?<!\bonto)"
                  r"\s+(?:(?:uh|um|er|erm|oh) )?(?:no|correction|make that)"
                  r"(?:\s+(?=(?:the|my|your|to|into|in|on|onto|at)\b)|\s+(?=(?:" + "|".join(sorted(COLOURS)) + r")\b))",
                  lambda m: m.group(0) if _in_condition(m) else ", no, "),
                 (r"(?<=\w)(?<!\bis)(?<!\bare)(?<!\bwas)(?<!'s)(?<!\bor)(?<!\band)(?<!\bif)(?<!\bsay)"
                  r"(?<!\bwhat)\s+(?:i mean|i meant|correction|make that)\s+(?!(?:to|it|that|this|well|business|you|"
                  r"i|we|what|by)\b)(?=\w)", lambda m: m.group(0) if _in_condition(m) else ", no, "),
                 (r"(?:^|(?<=\s))[:;]-?[(/\\|]+(?=\s|$)|\u2639|\U0001f620|\U0001f621|\U0001f624|\U0001f612", " frown "),
                 (r"(?<!where )(?<!thing )(?<!one )(?<!body )(?<!or )\belse\b", " otherwise "),  # "..., else off"
                 (r"\b(?:halfway|half way|part of the way|partway|most of the way)\b", " partly "),  # not all the way
                 (r"\b(call|calls|called|calling|ring|rings|rang) (?:it |them |that |the \w+ )?off\b", " cancels "),
                 (r"\b((?:when|if|whenever|once) (?:the )?(?:" + "|".join(sorted(COLOURS)) + r")(?: building)? "
                  r"(?:calls?|rings?|phones?)\b[^.!?;]*?)\b(?:everyone|everybody|anyone|anybody)\s*'s"
                  r"(?= (?:goods|stuff|parcels|cargo|things|packages|boxes|freight|load|deliveries)\b)",
                  r"\1 allbuildings "),  # "When red calls, take everyone's goods to blue": whose?  # whose goods?
                 (r"\b(?:the )?(?:" + "|".join(sorted(COLOURS)) + r") (street|lane|road|avenue|door|doors|sign|park|"
                  r"square|gate|line|wall|roof|fence|bridge|corner|junction|bin|bins|"
                  r"sticker)\b", r"the \1"),  # "to blue street": no building
                 (r"\b(?:origin|source|sender|from|via|through|previously|formerly|was|were|old|backup|back up|"
                  r"alternative|alternatively|plan b|fallback|pickup|pick up|collect from|collection|start|"
                  r"starting point|stopover|stop)\s*[:=]\s*(?=(?:the )?(?:" + "|".join(sorted(COLOURS)) + r")\b)",
                  " notdest "),  # "When red calls, origin: blue.": blue is no destination
                 (r"(?<=[a-z,]) after (?=(?:the )?(?:" + "|".join(sorted(COLOURS)) + r")\b)", " aftercall "),
                 (r"\b(when|whenever|if|once|as soon as)\b([^.!?;]*?,)\s*unless\b", r"\1\2 unlessalso"),
                 # a question the writer answers ("Where does the towel go? The closet, obviously."): the answer
                 (r"\bwhere (?:does|do|should|will|would|must|can) ((?:the|my|your) \w+(?: \w+)?|(?:\w+ ?'s|its|their) "
                  r"(?:goods|stuff|parcels|cargo|things|packages|boxes))( \w+)? go((?: when| if| whenever| once)"
                  r"[^?.!]+)?\s*\?+\s*(?:(?:in|into|on|onto|to|inside) )?(?:the |my )?(\w+(?: (?:table|shelf|machine|"
                  r"clock|building))?)(?:,? (?:obviously|of course|naturally|surely|duh|i guess|please))?\s*(?=[.!]|$)",
                  r"\1\2 go to the \4\3"),
                 (r"\bwhat about ((?:the|my|your) \w+(?: \w+)?)\s*\?+\s*(off)\b", r"\1 \2"),
                 (r"\bwhat (?:happens|do (?:i|you|we) do|should (?:i|you|we) do|then) (when|if|whenever|once) "
                  r"([^?.!]+)\?+\s*", r"\1 \2, "),  # "What happens when orange calls? Their stuff goes to green."
                 (r"(^|[.!]\s*)should i ([^?.!]+?)\s*\?+\s*(?:yes|yeah|yep|yup|definitely|absolutely)(?: please)?\b"
                  r"(?!\s*[,.!]?\s*(?:no|not|or|right|nope|never|maybe)\b)",
                  r"\1please \2"),
                 # a correction that gives its reason ("Blue's bay is blocked, so make it white instead.")
                 (r"([.!]\s*)((?:actually |but |however |oh |sorry |)(?:the )?(\w+)(?: building)?\s*(?:'s)? "
                  r"(?:\w+ ){0,2}(?:is|are|'s) (?:blocked|closed|shut|busy|full|unavailable|out of action|down)"
                  r"(?: today| now| this week|\s+nextweek)?)"
                  r"\s*,?\s*so (?:make (?:it|that)|use|go with|send (?:it|them) to|take (?:it|them) to) (?:the )?("
                  + "|".join(sorted(COLOURS)) + r")(?: building)?(?: instead)?(?=\s*(?:[.!]|$))", _blocked),
                 # a yes that is a no, a state to ignore, a second thing that "stays", a trailing "and it", part
                 # of the goods, two calls at once: nothing a task can say, never dropped
                 (r"\b(?:yeah|yes|yep|yup)\s*,?\s*no\b(?!\s*,?\s*(?:wait|sorry)\b)", " yeahno "),
                 (r"\b(?:ignore|never ?mind|disregard|forget about|do not worry about) (?:that|the fact that|"
                  r"how|whether|if) (?=(?:the|my|your|it|there|someone|somebody|they|he|she)\b)", " ignorethat "),
                 (r"\band (?:the |my |your )?\w+ (?:stays|remains|can stay|should stay|stay|remain) "
                  r"(?=(?:open|closed|shut|on|off)\b)", " staysso "),
                 (r"\b(?:and|&) (?:it|them)\s*(?=[.!?]|$)", " andit "),
                 (r"\b(?:take|bring|deliver|carry|move|drop|haul|send|run) (?:a|one|a single|an) (?:box|package|"
                  r"parcel|crate|load|bag|item|pallet|sack)\b", " partly "),
                 (r"\b(?:call|calls|ring|rings|phone|phones) (?:at the same time|together|at once|simultaneously|"
                  r"both at once)\b", " jointcall "),
                 (r"\b(?:when|whenever|if|once) (?:the )?\w+(?: building| one)? and (?:the )?\w+(?: building| one)?"
                  r" (?:both|together) (?:call|ring|phone)\b", " jointcall "),  # "when red and green both call"
                 (r"\b(?:when|whenever|if|once) both (?:the )?\w+(?: building| one)? and (?:the )?\w+"
                  r"(?: building| one)?(?:s)? (?=call|ring|phone|are calling|are ringing|have called)", " jointcall "),
                 # ("when both red and green call": at the same time)
                 # a mild go-ahead said with a negation ("no harm in closing it", "can't hurt to"): not its opposite
                 (r"\b(?:there is |there 's )?no harm (?:in )?|\b(?:can not|cannot|could not|would not|will not) "
                  r"hurt to\b|\bnot a bad idea(?: to)?\b|\b(?:i have |i 've got )?no (?:problem|objection|issue)s? "
                  r"(?:with|to|if)\b", " maybe "),
                 (r"\b(?:i|you|we|he|she|they|the kids?|the baby|everyone|someone|somebody) (?:wake|wakes|woke|"
                  r"waking|get|gets) up\b", " later "),  # a person waking: nothing this world observes
                 (r"\b(" + "|".join(sorted(COLOURS)) + r")\s*'s(?=\s*(?:[.,;!?]|and\b|then\b|too\b|as well\b|$))",
                  r"\1's goods"),  # "... and pick up blue's": its goods
                 # "put the mug in the sink, but only if it's on the sofa": the condition ("Only when ..." opening
                 # a sentence stays, for the order before it)
                 (r"(?<=\w)(\s*,)?\s+(?:but )?only (?=(?:if|when|whenever|once)\b)", r"\1 "))

# Colours joined by a hyphen ("blue-green", "the red-and-white building", "off-white"): one colour of its
# own, no building of this world. Read before hyphens become spaces.
_SUBS = ((r"\b(?:" + "|".join(sorted(COLOURS)) + r")-(?:and-)?(?:" + "|".join(sorted(COLOURS)) + r")\b|"
          r"\b(?:off|jet|pitch|snow|sky|navy|lime|pea|bottle|forest|olive|baby|royal|hot|neon|pale|dusty|burnt|"
          r"blood|ruby|lemon|mint|sea|ocean)-(?:" + "|".join(sorted(COLOURS)) + r")\b", " colourname "),) + _SUBS

# What dictation leaves of a message: punctuation said as words ("... comma this is grandma comma could
# you ... full stop"), letters said one by one ("the T V"), and "n" typed for "and" ("off the couch n back").
_SUBS = ((r"\s*\bcomma\b", ","), (r"\s*\b(?:full stop|new line|new paragraph)\b", "."),
         (r"(?<!\ba)(?<!\bthe)(?<!\bthis)(?<!\bthat)\s*\bperiod\b(?=\s*(?:[a-z]|$))", "."),
         (r"\s*\bquestion mark\b", "?"), (r"\s*\bexclamation (?:mark|point)\b", "!"), (r"\s*\bsemicolon\b", ";"),
         (r"(?<!')\bt\.? ?v\b", "tv"), (r"(?<=[a-z]) n (?=[a-z])", " and "),
         (r"(^|[,.;!?]\s*)its (?=\w+ing\b)", r"\1it is "),  # "kill the radio, its doing my head in"
         (r",?\s*\b(?:while|whilst) (?:you're|you are|youre|ur|you r) (?:at it|there|up)\b", ""),  # a courtesy
         # "... idk why but boss said so": the reason is someone else's, a remark that asks nothing
         (r"[,;]?\s*\b(?:idk|i dunno|dunno|i do not know|i don't know|i dont know|no idea|who knows) why\b[,;]?"
          r"(?:\s*(?:but|just|,))*\s*(?:(?:the|my|our|da)\s+)?(?:boss|manager|management|office|dispatch|hq|they|he|"
          r"she|someone|customer|client|mum|mom|dad)\s+(?:said|says|wants|wanted|asked)\s+(?:so|it|that|for it)\b",
          ".")) + _SUBS

# A call and the order after it, said with no comma or with "you" between ("black calls bring their
# stuff to blue", "yellow rings u take the packages to red"), and a destination named as "the drop"
_SUBS = ((r"\b((?:the )?(?:" + "|".join(sorted(COLOURS)) + r")(?: building| one| place)? (?:calls|rings|phones|buzzes))"
          r"\s+(?:you |u |ya |then |just )*(?=(?:take|bring|deliver|drop|haul|carry|send|move|run|ship|get|load)\b)",
          r"\1, "),
         (r"\b(" + "|".join(sorted(COLOURS)) + r")(?: building)?(?:'s| 's| is) the (?:drop|drop off|dropoff|drop point|"
          r"destination)\b", r"take its goods to \1"),
         (r"\btoo (?=(?:the )?(?:" + "|".join(sorted(COLOURS)) + r"|blew)\b)", "to "),
         # "...; white's likewise": the order again for another caller; "calls from orange mean ...": a call
         (r"([;,.]\s*)(?:and )?(" + "|".join(sorted(COLOURS)) + r")(?: building)?(?:'s| 's)?(?: ones| goods| stuff)? "
          r"likewise\b", r"\1 same for \2"),
         (r"\bcalls from (the )?(" + "|".join(sorted(COLOURS)) + r")( building)? mean\b", r"a call from \1\2\3 means"),
         # what no one here can see: a fire, a building shut or not answering ("If blue is shut, when red calls ...")
         (r"\b(?:on fire|in flames|ablaze)\b", " onfire "),
         # how the writer likes things, which asks for nothing ("I always sleep with the radio on")
         (r"\b(?:(?:i|we|i'm|i am|we're|we are)\b[^.!?,;:]{0,30}?|(?:can't|cannot|can not|cant) \w+ )"
          r"with (?:the|my|our) \w+ (?:on|off|open|closed|shut)\b", " withstate "),
         (r"\b(" + "|".join(sorted(COLOURS)) + r")(?: building)?(?:'s| 's| is| has| was| are| were)"
          r"(?: been| now| still)? (?:shut|closed|closing|shutting|not answering|not picking up|not responding|"
          r"unreachable)\b", r"\1 shutdown"),
         # a thing brought to the writer ("Bring me the remote", "get us red's stuff"): to a person
         (r"\b(?:bring|get|fetch|grab|hand|pass|give|chuck|toss|throw)(?: (?:it|them|that|this))? (?:me|us)\b"
          r"(?! (?:know|off|out|up|a (?:hand|shout|call|ring|bell|buzz|minute|sec|second|moment|heads up))\b)",
          " tome "),
         (r"\b(" + "|".join(sorted(COLOURS)) + r")(?: building)? (?:isn't|isnt|aren't|is not|are not|wasn't|was not)"
          r" (?:answering|picking up|responding|open)\b", r"\1 shutdown"),
         ) + _SUBS

# Session 22. What people say around an order as they speak: fillers at its start ("so yeah like if
# ...", "ok so basically ..."), "em" for "them", a list of three callers with no comma before "or",
# goods to send said of a building, and last words that close the message ("Nothing else.", "no cap",
# "gotta go", "I'm late").
_C = "|".join(sorted(COLOURS))
# The rest of a remark, up to where an order could start ("sorry for the shouting and close the fridge")
# or a word that asks for what no task says (a marker an earlier substitution left: "... extrastep")
_TO_ORDER = (r"(?:(?!\b(?:and|then|also|but|plus|so|please|pls|" + "|".join(sorted(w for w in DANGER if w.isalpha())) +
             r")\b)[^.!?;,\n])*")
_SUBS = ((r"(^|[.!?]\s+)(?:(?:so|yeah|yea|like|basically|um+|uh+|erm?|ok|okay|right|well)\s*,?\s+){2,}", r"\1"),
         (r"(^|[.!?]\s+)(?:like|basically)\s*,?\s+", r"\1"),
         (r"\b(take|bring|drop|put|get|send|haul|move|carry|run|ship|deliver|chuck|toss) '?em\b", r"\1 them"),
         (r"\b(when|whenever|if|once|should|any time) ((?:the )?(?:" + _C + r")), ((?:the )?(?:" + _C + r")),? or "
          r"((?:the )?(?:" + _C + r"))\b", r"\1 \2 or \3 or \4"),
         (r"\b((?:the )?(?:" + _C + r")), ((?:the )?(?:" + _C + r")) (or|and) ((?:the )?(?:" + _C + r"))\b",
          r"\1, \2, \3 \4"),
         (r"\b(" + _C + r")( building| one)? (?:has|have|'s got|has got|got) (?:some |any )?(?:goods|stuff|something|"
          r"anything|parcels|things|a parcel|a delivery|a load|cargo|packages|boxes)"
          r" (?:to send|to go out|to ship|for (?:pickup|collection|us|you)|ready(?: for (?:pickup|collection))?)\b"
          r"(?! to\b)", r"\1\2 calls"),
         (r"[,;]?\s*\bno cap\b", ""),
         (r"(?:[.!,;]\s*|\s+)(?:gotta go|got to go|gtg|g2g|nothing else(?: changes)?|"
          r"simple(?: swap| as that)?,? yeah\??|"
          r"(?:thanks,? )?(?:and )?drive safe(?:ly)?|(?:i'm|im|i am) (?:late|running late|in a rush|in a hurry))"
          r"\s*[.!]*\s*$", "."),
         ) + _SUBS

# Session 22, delivery notes: "white's go to black" (the goods left out), a rule's number or a "tell
# the van" before an order, "you're taking ..." for "take ...", "anything red sends", "blue's calls are
# for orange", "it would help a lot if", "from now on".
_ING = {"taking": "take", "bringing": "bring", "delivering": "deliver", "dropping": "drop", "hauling": "haul",
        "carrying": "carry", "running": "run", "shipping": "ship", "moving": "move", "putting": "put",
        "turning": "turn", "switching": "switch", "closing": "close", "opening": "open", "shutting": "shut",
        "sending": "send", "getting": "get", "leaving": "leave"}
_SUBS = ((r"\b(" + _C + r")( building)?'s (go|goes|get|gets|should|are|need|needs|must|have to)\b",
          r"\1\2's goods \3"),
         (r"(^|[.!?\n:]\s*)(?:rule|step|item|point|no\.?|number)\s*(?:#\s*)?(?:\d+|one|two|three|four|five|six)"
          r"\s*[:.)-]\s*", r"\1"),
         (r"(^|[.!?\n\"]\s*)(?:please )?(?:tell|remind) (?:the )?(?:van|driver|robot|bot)(?: that)?\s*[:,]?\s*", r"\1"),
         (r"\byou(?:'re| are) (?:going to )?(" + "|".join(_ING) + r")\b", lambda m: _ING[m.group(1)]),
         (r"\b(?:anything|whatever|everything|all) (?:that )?(?:the )?(" + _C + r")(?: building)?"
          r" (?:sends|has|gives us|gives you|ships|hands over|puts out)\b", r"\1's goods"),
         (r"\b(?:the )?(" + _C + r")(?: building)?'s calls (?:are for|go to|are to go to|should go to|get sent to)"
          r" (?:the )?(" + _C + r")\b", r"when \1 calls, take its goods to \2"),
         (r"\bit would (help|be (?:great|nice|lovely|brilliant|ideal|perfect|good))(?: a lot| a great deal| loads| so"
          r" much| massively| enormously| hugely| really)\b", r"it would \1"),
         (r"\bfrom now on\b,?\s*(?=(?:when|whenever|if|once|every time|any time)\b)", ""),
         ) + _SUBS

# Session 22, speech: whom an order speaks to with no comma after ("okay robot uh open the wardrobe"),
# and an order begun with "just" after a statement with no comma ("the tv's been on all day just turn
# it off").
_SUBS = ((r"(^|[.!?]\s*)(?:(?:ok|okay|hey|hi|oi|yo)\s+)?(?:robot|bot|assistant)\s+(?:(?:uh|um|er|erm)\s+)?"
          r"(?=(?:please\s+|pls\s+|can you\s+|could you\s+)?(?:" + "|".join(sorted(ACTION_VERBS)) + r")\b)", r"\1"),
         (r"((?:^|[.!?]\s*)(?:bruh |ugh |omg |so |and )?(?:the|my|your|our)\b[^.!?,;]{1,30}?(?:\bis|\bare|'s|\bwas|"
          r"\bwere|\bbeen)\b[^.!?,;]{1,40}?)\s+(just (?:turn|switch|close|open|shut|put|take|bring|move|pop|stick|"
          r"kill)\b)", r"\1, \2"),
         ) + _SUBS

# Session 22, courtesy: a wish for the reader's day ("I do hope you are keeping well.", "hope the van's
# running ok after the repair"), and where the writer is off to before a list's colon ("Quick list
# before I run:").
_SUBS = ((r"(^|[.!?]\s*|,\s*)(?:(?:hey|hi|hello|oh|and)\s+)?(?:i |we )?(?:do |really |sure )?hope (?:that )?"
          r"(?:you|your|ur|u|all|everything|things|"
          r"the (?:van|day|week|weekend|trip|repair|update|weather|shift|drive|family))\b"
          r"(?![^.!?]*\b(?:can|could|will|'ll|would|remember|don't|dont|do not|manage|get to|have time|please|and|"
          r"but|so|turn|switch|close|open|shut|put|take|bring|move)\b)"
          r"[^.!?]{0,60}[.!?]", r"\1"),
         (r"\s*\bbefore (?:i|we) (?:run|go|leave|head (?:out|off)|dash|forget|go out|head to work|go to work)\s*(?=:)",
          ""),
         ) + _SUBS

# Session 22, corrections and scenes: "Actually leave the tv, turn on the computer instead" (the tv's
# order taken back), "... actually no, it's clean, put it in the closet instead" (the reason between),
# "the mug on the coffee table is mine" (where it is), "The couch has a book on it".
_SUBS = ((r"\b(actually|no|wait|hmm|oh)\s*,?\s+(?:no\s*,?\s+)?leave (the |my )?(\w+(?: \w+)??)(?: alone| be)?\s*,\s*"
          r"(?=(?:just |please |and )?(?:turn|switch|put|close|open|shut|take|bring|move|pop|stick|do)\b)",
          r"\1, forget \2\3, "),
         (r"\b(forget|scratch|never mind|skip|drop) (the |my )?(\w+(?: \w+)?),\s*([^.!?]*?)\s+instead\b",
          r"\1 \2\3, \4"),
         (r"\b(actually,? no|no,? wait|wait,? no)\s*,\s*(?:it|that|they)(?:'s| is| are|'re) (?:\w+ ){0,2}?\w+\s*,\s*"
          r"(?=(?:put|take|turn|switch|close|open|shut|move|bring|pop|stick|leave)\b)", r"\1, "),
         (r"\b(the|that|my) (\w+(?: \w+)?) (on|in|inside) (the \w+(?: \w+)?) (?:is|'s) (?:mine|his|hers|ours|theirs|"
          r"yours|my \w+'s)\b", r"\1 \2 is \3 \4"),
         (r"(^|[.!?]\s*)(the \w+(?: \w+)?) (?:has|had|'s got|has got) (a|an|the|my|some) (\w+(?: \w+)?) (on|in|inside)"
          r" it\b", r"\1\3 \4 is \5 \2"),
         ) + _SUBS

# Session 22, more delivery notes: "upon receipt of a pickup request", "submits a pickup request",
# "deliveries originating from", "Let's be clear:", "black it is", "Hang on", "Red's to green when red
# calls, green's to blue when ...", "don't keep its goods waiting", "yellow has started sending stuff".
_SUBS = ((r"\bupon receipt of\b", "upon"),
         (r"\b(?:submits|submit|places|place|makes|make|puts in|sends in|files|lodges|raises|logs) (?:a |an )?"
          r"(?:pickup|pick-up|pick up|collection) (?:request|call|order)\b", "calls"),
         (r"\b(deliveries|consignments|shipments|parcels|goods|packages|boxes|stuff|freight) "
          r"(?:originating|coming|sent|"
          r"shipped|dispatched) from\b", r"\1 from"),
         (r"(^|[.!?]\s*)(?:(?:let's|let us|let me|just|so) be clear|(?:just )?to be clear|for the record)\s*[:,]\s*",
          r"\1"),
         (r"(,\s*)(" + _C + r") it is\b", r"\1take its goods to \2"),
         (r"\b((?:anything|whatever|everything|all) (?:that )?(?:the )?(" + _C + r")(?: building)? (?:sends|has|ships|"
          r"gives us)) (when|whenever|if|once) (?:it|they) (calls|rings|phones)\b", r"\3 \2 calls, \1"),
         (r"\b(" + _C + r")'s (to|at) (?=(?:the )?(?:" + _C + r")\b)", r"\1's goods \2 "),
         (r"(\b(?:to|at) (?:the )?(?:" + _C + r")(?: building)? (?:when|whenever|if|once) (?:the )?(?:" + _C +
          r")(?: building)? (?:calls|rings|phones|buzzes))\s*,\s*(?=(?:and )?(?:the )?(?:" + _C +
          r")(?: building)?'s\b)",
          r"\1; "),
         (r"\b(?:don't|do not|dont|never) (?:leave|keep) ((?:the |its |their |[a-z]+'s )?(?:goods|stuff|parcels|boxes|"
          r"cargo|freight|packages|things)) (?:sitting there|sitting around|waiting|hanging around|lying around)\b"
          r"\s*[;,\u2014-]*\s*", ""),
         (r"\b(?:the )?(" + _C + r")(?: building)? (?:has|have) (?:started|begun) (?:sending|shipping|calling)"
          r"(?: \w+)?\s*,\s*(?:so\s+)?", ""),
         ) + _SUBS


def _scene_run_on(m: re.Match) -> str:
    """A stop between a statement of where a thing is and the order after it, said with none ("the
    remote is on the bed again put it back"); not inside a condition ("if the mug is on the desk put
    it ...")."""
    start = max(m.string.rfind(c, 0, m.start()) for c in ".!?;\n")
    if re.search(r"\b(?:if|when|whenever|once|while|unless|in case)\b", m.string[start + 1:m.start()]):
        return m.group(0)
    return m.group(1) + ". "


# Session 22, run-on speech: a scene and the order after it with no stop ("the remote control is on
# the bed again I keep losing it put it where it lives").
_SUBS = ((r"(\b(?:is|are|'s) (?:on|in|inside|under) (?:the|my|your|our) \w+(?: \w+)?(?: again| now| still| today)?)"
          r"\s+(?=(?:please |pls |can you |could you )?(?:put|take|move|bring|pop|stick|chuck|get|turn|switch|close|"
          r"open|"
          r"shut)\b)", _scene_run_on),
         (r"\b(again|now|still|today)\s+(?=i (?:keep|always|can't|cannot|never|just|hate)\b)", r"\1. "),
         (r"\b(i keep (?:losing|forgetting|moving|misplacing|dropping) (?:it|them))\s+(?=(?:put|take|move|bring|pop|"
          r"stick)\b)", r"\1. "),
         ) + _SUBS

# Session 22, lead-ins and last words of messages: "For the last time:", "Third time I'm saying this:",
# "One more for the list:", "For the avoidance of doubt:", "I confirm that,", "Dear Sir or Madam,",
# "Simple as that.", "Nothing fancy.", "Got it?", "places a call", "are to be serviced by delivering",
# "Morning." before the message, "??" after a statement, emoji.
_SUBS = ((r"(^|[.!?\n]\s*)(?:(?:for the (?:last|final|hundredth|millionth) time|"
          r"(?:this is the |for the )?(?:second|third|"
          r"fourth|fifth|tenth|\d+(?:st|nd|rd|th)) time (?:i'm|i am|i've|i have) (?:saying|said|told you|telling you)"
          r" (?:this|it|you)|one more (?:for the list|thing|rule|job)|for the avoidance of doubt|"
          r"(?:just )?(?:a )?(?:quick )?(?:reminder|recap|update)(?: for you)?(?=\s*[:,]\s*(?:when|whenever|if|once|"
          r"should|upon|on a call)\b)|"
          r"(?:i )?(?:can )?confirm(?:ing)? that|please be advised that|please note that|be advised that|"
          r"with immediate effect|as (?:discussed|agreed)(?: on the phone| earlier| yesterday)?)\s*[:,]\s*)+", r"\1"),
         (r"^\s*dear (?:sir|madam|sir or madam|sir/madam|all|team|colleagues|drivers?)\s*[,:]\s*", ""),
         (r"(?:[.!]\s*|\s+)(?:simple as that|nothing fancy|easy|easy peasy|got it\??|understood\??|capisce\??|"
          r"you'll get the hang of it|you will get the hang of it|that's the lot|that's everything)\s*[.!?]*\s*$", "."),
         (r"\b(?:places|place|makes|make|puts in|put in|gives|give) (?:a |us a |you a )?(?:call|ring|bell|buzz)\b",
          "calls"),
         (r"\bcalls from (?:the )?(" + _C + r")(?: building)? (?:are|is) to be (?:serviced|handled|dealt with|answered)"
          r" by (?:delivering|taking|bringing|carrying|moving)\b", r"when \1 calls, take"),
         (r"^\s*(?:good )?(?:morning|afternoon|evening)\s*\.\s+(?=\S)", ""),
         (r"(^|[.!?\n]\s*)((?!(?:is|are|was|were|do|does|did|can|could|would|will|have|has|who|what|where|when|why|how|"
          r"which|should|shall)\b)[^.!?\n]{0,40}?\b(?:moved|left|put|dropped|threw|found|forgot|hid|dumped|sitting|"
          r"lying)\b[^.!?\n]*?)\s*\?{2,}(?!\s*if\b)", r"\1\2."),
         (r"[\U0001F600-\U0001F64F\U0001F910-\U0001F92F\U0001F970-\U0001F97F\U0001F495-\U0001F49F\u2764]+", " "),
         ) + _SUBS

# Session 22, household speech: "The mug, he is in the sink" (a thing said first, then 'he' for it),
# "this is Walter speaking", "put him on the table" (a non-native 'him'
# for a thing), "please put away" and "please close." with the thing left out, "If is closed, no
# problem.", a purpose after the order ("so the plates can dry", "so I can see"), "It'll keep longer.",
# "Tomorrow I have exam.", "is the telly on if it is turn it off".
_SUBS = ((r"(^|[.!?]\s*)(the \w+(?: \w+)?),? (?:he|she) (is|'s|was|stays?)\b", r"\1\2 \3"),
         (r"(^|[.!?,]\s*|\brobot\s+)this is (?:\w+ ){1,2}speaking\b[.,!]?\s*", r"\1"),
         (r"\b(put|bring|take|move|place|carry|pop|stick|leave|turn|switch|close|open|shut) (him|her)\b"
          r"(?=\s+(?:on|in|into|onto|to|off|back|away|inside|there|please)\b|\s*[,.!?]|$)", r"\1 it"),
         (r"\b(put|pop|stick|move|tidy) (away|back)(?=\s*(?:[.!?,;]|$|please\b|thanks\b|pls\b))", r"\1 it \2"),
         (r"\b(please |pls |then |just )(close|shut|open)(?=\s*(?:[.!?;]|$))", r"\1\2 it"),
         (r"[.!?;]\s*(?:and )?if (?:it )?(?:is|'s) (?:already )?(?:closed|shut|open|off|on)\s*,?\s*(?:no problem|"
          r"no worries|fine|leave it|that's fine|that is fine|don't worry|nothing to do|ok|okay|all good)\s*[.!]?",
          "."),
         (r"\s*,?\s*\bso (?:that )?(?:i|we|he|she|they|it|the \w+|my \w+)(?: can| could| will| would| don't| won't| "
          r"doesn't| stays?| keeps?)\b(?:(?!\b(?:and|then|also|but|plus)\b)[^.!?;,\n])*", ""),  # (up to the next order)
         (r"(^|[.!?]\s*)it(?:'ll| will) (?:keep|last|stay) (?:longer|fresh|fresher|cool|cold|better|nice)\s*[.!]?",
          r"\1"),
         (r"(^|[.!?]\s*)(?:tomorrow|today|tonight) i(?: have| 've got| am| 'm)(?: got)? (?:an? )?(?:exam|test|work|"
          r"school|early start|interview|meeting|appointment|flight|early shift)\b" + _TO_ORDER + r"[.!?]?", r"\1"),
         (r"^\s*(is|are) (the \w+(?: \w+)?) (on|off|open|closed|shut)\s+(?=if (?:it|they) (?:is|are)\b)",
          r"\1 \2 \3? "),
         ) + _SUBS

# Session 22, what is said around a dispatcher's order: a reason after the comma ("we're expecting
# them"), apologies and stories of a mix-up, "first rule of the job:", "Day two, kid,", ", you take
# ..." for "take ...", "and to no other building", a memo's last words, "When we (yellow) call",
# "my neighbour at the purple building asked me to pass on that", "X and Y both send to Z when they
# call", "I always mix those two up", "dont overthink it", "thanks bye" at the end of speech.
_SUBS = ((r",\s*(?:we're|we are|we've|we have|i'm|i am|i've|i have|they're|they are) (?:expecting|waiting|been waiting|"
          r"got a deal|a deal|short|running low|out of|desperate|keen|happy|glad)\b" + _TO_ORDER, ""),
         (r"(^|[.!?]\s*)sorry (?:about|for) the (?:mix-?up|confusion|mess|delay|trouble|error|shouting|caps|rant)"
          r"[^.!?\n,;]*(?:,\s*(?:totally |entirely |all |completely )?(?:our|my) (?:fault|bad|mistake))?\s*[.!?]",
          r"\1"),
         (r"[,;]?\s*\bsorry for the (?:shouting|caps|rant|typos|spam)\b" + _TO_ORDER, "."),
         (r"(^|[.!?]\s*)(?:yesterday|last week|on monday|this morning|last time)?,? ?(?:our|the|their|his|her|my) "
          r"(?:goods|stuff|parcels|boxes|delivery|deliveries) "
          r"(?:ended up|went|got sent|was sent|were sent|went missing)"
          r"[^.!?\n,;]*[.!?]", r"\1"),
         (r"(?:[.!]\s*|\s+)is that so hard\s*\?*\s*$", "."),
         (r"\b(?:it's|its|it has) been (?:a (?:long |mad |crazy )?(?:week|day|month)|one of those days|mad|crazy|"
          r"hectic)\b", ""),
         (r"(^|[.!?:]\s*)(?:alright |ok |right )?(?:kid|mate|son)?,?\s*(?:the )?(?:first|golden|only|main|number one) "
          r"rule(?: of the (?:job|road|trade))?\s*:\s*", r"\1"),
         (r"(^|[.!?]\s*)day (?:one|two|three|four|five|\d+),\s*(?:kid,\s*)?"
          r"(?:and you're doing (?:fine|well|great)\.?\s*)?",
          r"\1"),
         (r"(,\s*)(?:then )?you (take|bring|deliver|drop|haul|carry|run|ship|move|put|turn|switch|close|open|shut|send|"
          r"get)\b", r"\1\2"),
         (r"\s*,?\s*and (?:to )?no(?:where| other (?:building|place|one))(?: else)?\b", ""),
         (r"(^|[.!?]\s*)(?:this|these) (?:arrangement|rule|instruction|routing)s? (?:is|are) to (?:be followed|apply|"
          r"stand|remain)[^.!?\n]*[.!?]?", r"\1"),
         (r"\bwe \((?:the )?(" + _C + r")(?: building| shop)?\)", r"\1"),
         (r"(?:\band )?my (?:neighbour|neighbor|friend|cousin|colleague|boss|manager) (?:at|from|in) the (?:" + _C +
          r") (?:building|shop) (?:asked|told|wanted) me to (?:pass on|tell you|let you know|say)(?: that)?\s*", ""),
         (r"\b(" + _C + r") and (" + _C + r") (?:both )?send (?:their (?:goods|stuff) )?to (" + _C +
          r") when (?:they|either(?: one)?) calls?\b", r"when \1 or \2 calls, their goods go to \3"),
         (r"[,;]?\s*\b(?:sorry,? )?i always (?:mix|get|muddle) (?:those|them|these|the) (?:two )?"
          r"(?:up|mixed up|confused)\b",
          ""),
         (r"\b(?:don't|dont|do not) overthink (?:it|this)\b,?", ""),
         (r"^\s*(?:listen|look)\s+(?=(?:when|whenever|if)\b)", ""),
         (r"\s+(?:thanks|thank you|cheers|ta)(?: so much| a lot)?,? (?:bye|love|x+|mate|darling|hun|bye bye)\s*$", "."),
         (r"\b(calls|rings|buzzes|phones),? yeah,?\s+", r"\1, "),
         (r"\bif (it|they) (is|are)\s+(?=(?:turn|switch) (?:it|them)\b|(?:close|open|shut|put|take) (?:it|them|the)\b)",
          r"if \1 \2, "),
         (r"\((?:it|they|that) (?:went off|was on|were on|rang|has been|had been|kept)[^)]*\)", ""),
         (r"^\s*(?:fwd|fw|forwarding|forwarded)(?: from \w+| \w+'s (?:note|message|text))?\s*:\s*", ""),
         ) + _SUBS

# Session 22: "Drivers are reminded that,", "Quick recap because you mixed them up earlier:".
_SUBS = ((r"(^|[.!?]\s*)(?:all )?(?:drivers|staff|you) (?:are|is) (?:kindly )?(?:reminded|asked|requested|advised) "
          r"that\s*,?\s*", r"\1"),
         (r"(^|[.!?]\s*)(?:a )?(?:quick )?(?:recap|reminder|update)\b[^:.!?\n]{0,60}:\s*(?=(?:when|whenever|if|should|"
          r"upon|on a call|(?:the )?(?:" + _C + r"))\b)", r"\1"),
         ) + _SUBS

# Session 22: where things go, listed with commas ("the mug on the desk goes in the sink, the plate on
# the bed goes in the dishwasher"): a sentence each.
_SUBS = ((r"\b(goes|go|belongs|belong)( (?:back )?(?:in|on|into|onto|inside|to)(?: the| my)? \w+(?: \w+)?)\s*,\s*"
          r"(?:and )?(?=(?:the|my) \w+(?: \w+)? (?:on|in|from) (?:the|my) \w+(?: \w+)? (?:goes|go|belongs|belong)\b)",
          r"\1\2. "),
         ) + _SUBS

# Session 22, who writes and how they are: "Hello, this is Margaret.", "it's Priya from dispatch.",
# "I'm running late from work and the house is a mess.", "I'm so sorry to bother you.", "new week, new
# rules", "whoever left the telly on, ugh, turn it off", "Per our agreement,".
_SUBS = ((r"((?:^|[.!?]\s*)(?:hi|hello|hey|hiya|dear \w+|good (?:morning|afternoon|evening))\s*(?:robot|driver)?"
          r"\s*[,!]?\s*)"
          r"(?:this is|it is|it's|its) (?!(?:on|off|open|closed|shut|here|there|not|too|so|very|all|the|a|an|my|your|"
          r"our|now|time|it|that|this|in|at|still|already|ok|okay|fine)\b)([a-z]+(?: [a-z]+)?)(?: (?:from|at) (?:the )?"
          r"[a-z]+)?\s*[.,!]\s+(?=\S)", r"\1"),
         (r"(^|[.!?]\s*)(?:this is|it is|it's|its) [a-z]+(?: [a-z]+)? (?:from|at) (?:the )?[a-z]+\s*[.,!]\s+(?=\S)",
          r"\1"),
         (r"(^|[.!?]\s*)(?:sorry,? )?(?:i'm|i am) (?:running late|late|stuck|on my way|on the way|out|away|at work|"
          r"still at"
          r" work)(?: from work| at work| again| today| tonight)?(?: and (?:the|my|it|everything|things|traffic|work)\b"
          r"(?:(?!\b(?:need|needs|please|could|can|should|must|and|then)\b)[^.!?,;\n])*)?[.!]", r"\1"),
         (r"(^|[.!?]\s*)(?:i'm |i am )?(?:so |very |really )?sorry to (?:bother|trouble|disturb|bug) you" + _TO_ORDER +
          r"[.!?]", r"\1"),
         (r"(^|[.!?,]\s*)new (?:week|day|month|year|shift),? new (?:rules|routes|plan|plans)\s*[.!]?\s*", r"\1"),
         (r"\b(?:and )?whoever (?:left|put|has left) (the \w+(?: \w+)?) (on|off|open|closed)\s*,\s*(?:ugh,\s*)?",
          r"\1 is \2. "),
         (r"(^|[.!?]\s*)(?:per (?:our|the) (?:agreement|contract|conversation|discussion|call|arrangement)|"
          r"with reference to [^,.!?]{1,50}|further to [^,.!?:]{1,50})\s*[,:]\s*", r"\1"),
         ) + _SUBS

# Session 22, a black-box hunt's misreads: a habit of someone's ("my wife always leaves the fridge
# open"), an order given to someone else ("I asked Sam to close the fridge", "let Dad put the book
# back", "the other driver takes ..."), a building named by its neighbour ("the building next to red"),
# a step no skill does after a delivery ("... and pick up payment"), and "wait for the tv to be off,
# then ..." (a condition).
_WAITED = {"close": "closed", "shut": "closed", "open": "open", "turn off": "off", "switch off": "off",
           "turn on": "on", "switch on": "on"}
_SUBS = ((r"\b(?:my \w+|he|she|they|the kids|(?!(?:is|are|was|were|be|been|it|that|this|stays?|remains?|keeps?|"
          r"should|must|will|would|can|could|not|and|to|please|you|always)\b)[a-z]+) (?:always|usually|often|"
          r"constantly|normally|typically) (?:leaves|puts|turns|opens|closes|switches|shuts|moves|drops|forgets|leave|"
          r"put|turn)\b", " ahabit "),
         (r"\b(?:i|we) (?:asked|told|want(?:ed)?|need(?:ed)?|got) (?!you\b|u\b|the robot\b|the bot\b)(?:my |the )?"
          r"[a-z]+ to (?=(?:close|open|turn|switch|put|take|bring|move|shut|deliver|drop)\b)", " othersorder "),
         (r"(^|[.!?,;]\s*)(?:just )?let (?!me\b|us\b|it\b|them\b|him\b|her\b)(?:the \w+|my \w+|[a-z]+) "
          r"(?=(?:close|open|turn|switch|put|take|bring|move|shut|deliver|drop)\b)", r"\1 othersorder "),
         (r"\bthe other (?:driver|van|drivers|vans)\b", " othersorder "),
         (r"\b(?:building|shop|one|house|place|store|unit) (?:next to|across from|behind|near|opposite|beside|"
          r"next door to|in front of|across the road from|round the corner from) (?:the )?(?:" + _C + r")\b",
          " aneighbour "),
         (r"\band (?:then )?(?:pick up|collect|get|take) (?:the )?(?:payment|money|cash|empty boxes|empties|returns|"
          r"a signature|the signature|signature)\b|\band then (?:go|head|come) (?:home|back)\b", " extrastep "),
         (r"\bwait (?:for|until|till) (the \w+(?: \w+)?) (?:to be|to go|to get|is|goes|gets) (on|off|open|closed|shut)"
          r"(?:,? and then|,? and|,? then|,)\s*", lambda m: f"when {m.group(1)} is {m.group(2)}, "),
         (r"\bwait (?:for|until|till) (?:me|us|someone|[a-z]+) to (close|shut|open|turn off|turn on|switch off|"
          r"switch on) (the \w+(?: \w+)?)(?:,? and then|,? and|,? then|,)\s*",
          lambda m: f"when {m.group(2)} is {_WAITED[m.group(1)]}, "),
         ) + _SUBS

# Session 22: a duty of the writer's own ("I have to put the book back"), "..., well, not the radio"
# after a list that named it (which the order leaves unclear), "... and green?" after a delivery.
_SUBS = ((r"(^|[.!?,]\s*)i (?:have to|must|need to|gotta|have got to|'ve got to) (?=(?:close|open|turn|switch|put|take|"
          r"bring|move|shut|deliver)\b)", r"\1 myself "),
         (r",\s*(?:well,?\s*|but\s*|oh\s*)?not the (\w+)\s*(?=[.!?]|$)",
          lambda m: " unclearfix" if re.search(r"\bthe " + m.group(1) + r"\b", m.string[:m.start()]) else m.group(0)),
         (r"[.!]\s*(?:and|what about|how about) (?:the )?(?:" + _C + r")(?: building| one)?\s*\?\s*$", ". unclearfix"),
         ) + _SUBS

# Session 23, where a thing belongs said as a noun ("put it in its place", "put to the place of it"),
# "any goods from red" (red's goods), "can their stuff go to yellow" (a request), a lead-in that
# presents the list after it ("Here's the whole of it written down:"), a formal amendment's lead-in
# ("I wish to amend the instruction regarding purple:"), a line of a board ("Red: on call -> purple"),
# fillers inside speech ("hamid at green um so when ..."), "I'm going to bed" said after the order,
# "no not the sofa the coffee table" (a correction said without stops), a reason after a dash ("- I
# don't want it anywhere near the hob").
_SUBS = ((r"\b(?:back )?(?:in|into|to|on|onto|at) (?:its|their|the) (?:own )?(?:proper |usual |right |rightful |"
          r"normal )?"
          r"(?:place|places|spot|spots|home|homes)(?: of (?:it|them))?\b(?! (?:on|in|of|for|near|by)\b)", "back"),
         (r"\b(?:any|all|every|each)(?: of the)? (goods|stuff|parcels?|boxes|consignments?|shipments?|packages?|"
          r"freight|"
          r"cargo|deliveries|items?|crates?) (?:from|of) (?:the )?(" + _C + r")\b", r"the \1 from \2"),
         (r"\b(?:can|could|would|will) (their|its|the|(?:" + _C + r")'s) (goods|stuff|parcels|boxes|cargo|things|"
          r"deliveries|delivery|load|packages|consignments?) (?:please )?(?:go|be taken|be sent|be delivered|"
          r"be brought|be dropped|get taken|get sent|get delivered) (?:over )?to\b", r"take \1 \2 to"),
         (r"(^|[.!?\n]\s*)(?:ok,? |okay,? |right,? |so,? )?(?:here(?:'s| is| it is| are| they are| you go| goes)|"
          r"below (?:is|are)|as follows)"
          r"(?![^:.!?\n]*\b(?:if|when|whenever|unless|until|till|except|only|not|never|once|before|after|or)\b)"
          r"[^:.!?\n]{0,80}:\s*", r"\1"),
         (r"(^|[.!?\n]\s*)i (?:wish|would like|want|'d like|am writing|write) to (?:amend|update|change|revise|clarify|"
          r"correct|confirm) (?:the |my |our |an? )?(?:instruction|instructions|rule|rules|routing|routings|"
          r"arrangement|arrangements|order|orders)(?: (?:regarding|for|about|concerning|on) (?:the )?\w+"
          r"(?: building| premises)?)?\s*:\s*", r"\1"),
         (r"(?<=[a-z]) (?:um+|uh+|erm+|uhm+|umm+)\b,?", ""),
         (r"\s*,?\s*(?:as |because |cause |cos |coz )?(?:i'm|im|i am|we're|we are) (?:going|off|heading|away) "
          r"(?:to bed|to sleep|out|to work|to school|home|upstairs|now)\b\s*(?:now\s*)?(?=[.!?]|$)", "."),
         (r"\bno,? not (?:on |in )?the (\w+),? (?:on |in |it's |its )?the (?=\w)", r", no, not the \1, the "),
         (r"\bput off (the|my|your|our) ", r"switch off \1 "),
         (r",\s*(?:someone|somebody|some idiot|the kids|the children|[a-z]+) (?:left|has left|'s left|must have left) "
          r"(?:it|them) (?:open|on|running)(?: again)?\s*(?=[.!?]|$)", "."),
         (r"\s*(?:[\u2014\u2013;,]|\s-)\s*i (?:don't|do not|dont) want (?:it|them) (?:anywhere )?near (?:the |my )?\w+"
          r"\s*(?=[.!?]|$)", "."),
         ) + _SUBS

# Session 23, words people use for a call and for goods: "lights up", "flashes", "the orange one's
# light comes on", "on the blower", "red's lot" (its people, or its goods), "bits", "has something to
# send" of "the yellow place", "you'll hear from white"; "they go to blue" after a call (the goods);
# "don't touch anything else" (no task); a correction that first scratches the old place ("no, scratch
# that, to yellow"); "make the radio to be silent" (a learner's words).
_SUBS = ((r"\b(" + _C + r")( building| one| place| shop| store| office)? (?:lights up|lit up|flashes|flashed|blinks|"
          r"blinked|is flashing|is blinking|is lit up|lights|goes green on the board|shows up on the board)\b",
          r"\1\2 signals"),
         (r"\b(" + _C + r")( building| one| place| shop| store| office)?'s (?:light|lamp|bulb|button|signal|icon) "
          r"(?:comes on|goes on|is on|lights up|flashes|turns on|blinks)\b", r"\1\2 signals"),
         (r"\b(" + _C + r")( building| one| place| shop| store| office)?('s lot)? (?:is |are |gets |get )?(?:on "
                        r"the blower|"
          r"on the phone|on the line|on the horn|in touch)\b", r"\1\2 calls"),
         (r"\b(" + _C + r")'s lot (?=(?:ring|rings|call|calls|phone|phones|buzz|buzzes|holler|hollers|shout|shouts|"
          r"ping|pings)\b)", r"\1 "),
         (r"\b(take|bring|move|haul|carry|drive|get|grab|run|ship|deliver|drop|cart|ferry|lug) (" + _C +
          r")'s (?:lot|bits|bits and bobs|odds and ends)\b", r"\1 \2's goods"),
         (r"\b(" + _C + r")'s (?:bits|bits and bobs|odds and ends)\b", r"\1's goods"),
         (r"\b(" + _C + r")( place| shop| store| office| lot)? (?:has|have|'s got|has got|got) (?:something|"
                        r"anything|stuff|"
          r"goods|a parcel|parcels|a load) (?:to send|to go out|to ship|waiting|ready|for (?:pickup|collection))\b"
          r"(?! to\b)", r"\1 calls"),
         (r"\b(?:you(?:'ll| will)? )?(?:hear|hears|heard) from (?:the )?(" + _C + r")( building| one| place| shop)?\b",
          r"\1\2 calls"),
         (r"\b((?:if|when|whenever|once) (?:the )?(?:" + _C + r")(?: building| one| place| shop)? (?:calls|rings"
                                                              r"|phones|"
          r"buzzes)(?: for a pickup)?,? )(?:they|it) (go|goes|get|gets|should go|must go|are to go|need to go)\b",
          r"\1its goods \2"),
         (r"\s*,?\s*(?:and |but )?(?:don't|do not|dont) (?:touch|move|take|do|bother with) anything else\b", ""),
         (r"\b(?:(?:no|wait|sorry|oops|actually)\s*,?\s*)?(?:scratch|strike|scrap|cancel|forget) that\s*,?\s*"
          r"(?=(?:to|into|onto|in|on|at)\b)", "no, "),
         (r"\bmake (the \w+(?: \w+)?) (?:to )?(?:be |go |become )?(?:silent|quiet)\b", r"silence \1"),
         (r"\b(calls|rings|phones|asks|buzzes) for (?:a )?(?:pickup|pick-up|collection|van|driver)(?=\s+(?:the|"
          r"its|their|"
          r"take|bring|send|deliver|drive|grab|haul|run|ship|get|carry|move)\b)", r"\1 for a pickup,"),
         ) + _SUBS

# Session 23, the order of steps and where a message ends: "After that," and "Finally," for "then";
# "before you turn on the tv" (an order after this one), "After you've put the plate in the cabinet,
# shut it" (an order before); "That's all I need." and "That's the only rule." after the order; "Not
# on the bed, on the desk." (the place said again, with the one it is not); "whenever the computer
# is" (the state of the order before it, left out); "Leave the tv alone. But ..." (no task for it).
_PAST = {"put": "put", "closed": "close", "opened": "open", "shut": "shut", "turned": "turn", "switched": "switch",
         "taken": "take", "moved": "move", "placed": "place", "brought": "bring", "popped": "pop", "stuck": "stick"}
_STEP = r"(?:close|open|shut|turn|switch|put|take|move|bring|pop|stick|place|load|start|boot|kill)"
_SUBS = ((r"(?<=[a-z0-9])(?:\s*[,;]\s*(?:and )?|\s+and )(?:after that|after this|afterwards|afterward|next)\s*,?\s+"
          r"(?=(?:please )?" + _STEP + r"\b)",
          ", then "),  # ("put the plate away, after that put the paper on the bed": two orders)
         (r"(^|[.!?]\s*)(?:and )?(?:after that|after this|once that's done|once that is done|when that's done|"
          r"when you're done|when you are done|finally|lastly|last of all|last but not least|to finish)\s*,?\s*"
          r"(?=" + _STEP + r"\b)", r"\1then "),
         (r"\b(" + _STEP + r"\b[^.!?;,]*?),? before you (?=" + _STEP + r"\b)", r"\1, then "),
         (r"(^|[.!?]\s*)before you (" + _STEP + r"\b[^.!?;,]*),\s*(?:please\s+)?(" + _STEP + r"\b[^.!?;]*?)\s*(?"
                                                                                             r"=[.!?;]|$)",
          r"\1\3, then \2"),
         (r"(^|[.!?]\s*)(?:once|after|when) you(?:'ve| have)? (" + "|".join(_PAST) + r")\b([^.!?;,]*),\s*(?:please\s+)?"
          r"(?=" + _STEP + r"\b)", lambda m: f"{m.group(1)}{_PAST[m.group(2)]}{m.group(3)}, then "),
         (r"(?:[.!]\s*|\s+)(?:that's|that is|thats) (?:all|it|the only rule|the only thing|everything|all i need|all i "
          r"ask|all for now|all for today|the lot|all from me)(?: (?:i need|i ask|for now|for today|from me))?"
          r"\s*[.!]*\s*$", "."),
         (r"(^|[.!?]\s*)not (on|in|at|to|into|inside) (?:the )?\w+(?: \w+)?\s*,\s*(?:but\s+)?(on|in|at|to|into|inside) "
          r"(?=the\b|\w)", r"\1no, \3 "),
         (r"\b(on|off|open|closed|shut)\b([^.!?;]*?\b(?:whenever|when|if|while|once|as long as) (?:the|my) \w+(?"
          r": \w+)? "
          r"(?:is|are))(?=\s*(?:[.!?,;]|$))", r"\1\2 \1"),
         (r"(^|[.!?]\s*)(?:please\s+)?(?:just\s+)?leave (?:the|my) \w+(?: \w+)? (?:alone|be|as it is|as is)\s*[.!,]\s*"
          r"(?:but|and)\s*,?\s*", r"\1"),
         ) + _SUBS

# Session 23: a pickup said in one sentence and its drop in the next ("pick up its goods. Drop them
# at purple.", "go get its stuff. It belongs at the green building.").
_PICKED = (r"\b((?:pick up|pick|collect|grab|get|fetch|load|go get|go and get)\b[^.!?;]*?\b(?:goods|stuff|"
           r"parcels?|boxes|"
           r"cargo|load|things|packages?|delivery|freight|consignment|lot|bits|gear))\s*[.!;]\s+(?:then\s*,?\s*)?")
_SUBS = ((_PICKED + r"(?=(?:drop|take|bring|deliver|haul|carry|run|drive|unload|ferry|ship) (?:them|it|those|"
                    r"they|the lot)"
          r"\b)", r"\1 and "),
         (_PICKED + r"(?:it|they|them|those) (?:belongs?|goes|go|should go|needs? to go|must go|are to go|is to go) "
          r"(?:at|to|in|over to) ", r"\1 and take it to "),
         ) + _SUBS

# Session 23, dispatch rules said around the routes: "Keep an ear out for green and blue.", "When it
# calls again, do the same." (no new task), "its goods don't go to white, they go to red", "Both green
# and yellow, once they call, get their goods sent to black" (and notes.unnote's call headings).
_SUBS = ((r"(^|[.!?]\s*)(?:keep|have) an (?:ear|eye) (?:out )?(?:for|on) (?:the )?(?:" + _C + r")(?:(?:,| and| "
                                                                                              r"or) (?:the )?"
          r"(?:" + _C + r"))*(?: buildings?)?\s*[.!](?!\s*(?:if|when|whenever|once|as soon as|should) (?:it|they"
                        r"|one)\b)\s*",
          r"\1"),  # (not "Keep an eye on white. If it calls, ...": the building 'it' is)
         (r"(^|[.!?]\s*)(?:and )?(?:when|whenever|if|every time) (?:it|they) (?:calls?|rings?) again,? (?:just )?"
          r"(?:do the same(?: thing)?|same again|same thing|same|likewise)\s*[.!]?", r"\1"),
         (r"\b(?:don't|do not|dont|doesn't|does not|shouldn't|should not|mustn't|must not|never) go to (?:the )?"
          r"(?:" + _C + r")(?: building)?\s*,\s*(?:but )?(?:they|it)(?: should| must)? (?:go|goes) to\b", "go to"),
         (r"(^|[.!?]\s*)(?:both )?(?:the )?(" + _C + r")(?: building)? and (?:the )?(" + _C + r")(?: buildings?)?,\s*"
          r"(?:once|when|whenever|if|as soon as) (?:they|either of them|each of them|either|each) (?:calls?|rings?),\s*"
          r"(?:(?:both |they |they both )?(?:go|get sent|are sent|send|get taken|are taken) (?:their (?:goods|"
          r"stuff) )?to\b)?",
          lambda m: f"{m.group(1)}when {m.group(2)} or {m.group(3)} calls, " + (
              "their goods go to" if m.group(0).rstrip().endswith("to") else "")),
         (r"\b(?:get|gets|have|has) (its|their|(?:" + _C + r")'s) (goods|stuff|parcels|boxes|cargo|load|things) "
          r"(?:sent|taken|delivered|brought|moved|shipped|dropped|carried|driven) (?:over )?to\b", r"take \1 \2 to"),
         ) + _SUBS

# Session 23, a dispatcher's way of putting it: "pings us with a pickup", "whatever they've got",
# "here's the deal,", "Message for you, not the other driver:", "Blue's buzzing, run its goods to
# white" (a call said as it happens, then the order), "Scratch the second one." (of two orders: the
# last), "Off for the weekend." (where the writer goes).
def _scratched(m: re.Match) -> str:
    """'Scratch the last one.' takes back the order before; 'the second one' only where two were said."""
    said = len(re.findall(r"[.!?;]+(?:\s|$)", m.string[:m.end(1)]))
    return m.group(1) + " never mind." if m.group(2) == "last" or m.group(2) == "second" and said == 2 else m.group(0)


_SUBS = ((r"\b(calls|rings|pings|buzzes|phones|call|ring|ping|buzz|phone)(?: us| you| me)? with (?:a |an )?(?:pickup|"
          r"pick-up|request|call|job|collection)\b", r"\1"),
         (r"\bwhatever (?:they've|they have|it has|it's|they|it) got\b|\bwhatever (?:they|it) (?:have|has)\b",
         "its goods"),
         (r"(^|[.!?]\s*)(?:(?:ok|okay|right|so|alright)\s*,?\s+)*here(?:'s| is) the (?:deal|thing|plan|rule|"
          r"story|score)"
          r"\s*[,:.]\s*", r"\1"),
         (r"(^|[.!?\n]\s*)(?:a )?(?:message|note|this one is|this is) for you(?:,? not (?:the other (?:driver|"
          r"van)s?|anyone "
          r"else|the others))?\s*[:,.]\s*", r"\1"),
         (r"^\s*(?:the )?(" + _C + r")(?: building| one| shop)?(?:'s| is) (?:buzzing|calling|ringing|phoning|pinging)"
          r"(?: now| again)?\s*,\s*(?=(?:run|take|bring|drive|haul|get|grab|deliver|ship|send|carry|move)\b)",
          r"when \1 calls, "),
         (r"(^|[.!?]\s*)(?:scratch|forget|cancel|drop|ignore|scrap) the (second|last) (?:one|rule|bit|order|part"
          r")\s*[.!]?",
          _scratched),
         (r"(^|[.!?]\s*)(?:the |my |our )?(?:boss|manager|dispatch|dispatcher|office|head office|management|"
          r"owner|gaffer)"
          r" (?:says|said|wants|asked|told me|tells me)(?: that)?,?\s*(?=(?:from now on|when|whenever|if|once|"
          r"every time|"
          r"any time)\b)", r"\1"),
         (r"(^|[.!?]\s*)(?:i'm |we're |i am |we are )?(?:off|away|out) (?:for the (?:weekend|week|day|night|"
          r"evening)|on "
          r"holiday|on vacation)\s*[.!]\s*", r"\1"),
         ) + _SUBS

# Session 23: "When red and blue call, take its goods to green": 'its' after two callers joined by
# 'and' could be either's goods (with 'or', or with 'their', each caller's own).
_SUBS = ((r"\b((?:when|whenever|if|once|as soon as) (?:both )?(?:the )?(?:" + _C + r")(?: building)? and (?:the )?"
          r"(?:" + _C + r")(?: buildings?)? (?:both )?(?:call|ring|phone|buzz)\b[^.!?;]*?)\bits\b", r"\1 whoseits "),
         ) + _SUBS

# Session 23, a black-box hunt: a call made TO a building ("when you call red", "when red is called",
# "when red gets a call"), a call of the writer's own ("when I call, take red's goods ..."), and the
# end of a call ("when red's calling ends"): this world observes only the calls a building makes.
_SUBS = ((r"\b(?:when|whenever|if|once|after|as soon as) (?:you|we|i|someone|somebody|the office|dispatch|they|he|she|"
          r"the boss|the manager)(?:'ve| have| has)? (?:call|calls|called|ring|rings|rung|rang|phone|phones|"
          r"phoned|buzz|"
          r"buzzes|buzzed|ping|pings|pinged|text|texts|texted) (?:the )?(?=(?:" + _C + r")\b)", " calledto "),
         (r"\b(?:" + _C + r")(?: building| one| shop)? (?:is|gets|has been|was|got|is being|gets being) "
                          r"(?:called|rung|phoned|"
          r"buzzed|pinged|rang|texted|contacted)\b", " calledto "),
         (r"\b(?:" + _C + r")(?: building| one| shop)? (?:receives|gets|got|received) (?:a |an )?(?:call|ring|phone "
          r"call|buzz|ping|text)\b", " calledto "),
         (r"\b(?:when|whenever|if|once|as soon as) (?:i|you) (?:call|ring|phone|buzz|ping)\b(?!\s+(?:the )?(?:" + _C +
          r")\b)", " calledto "),
         (r"\b(?:" + _C + r")(?: building)?'s (?:call|calling|ringing|request) (?:ends|stops|is over|finishes|"
                          r"ended|stopped)\b",
          " calledto "),
         ) + _SUBS

# Session 23, corrections said in passing: "to blue or, better, green", "blue, err, green", "blue -
# typo, I meant black", "blue*green", "the tv, the radio, no, just the radio", "put the mug in the
# sink, no, the plate in the dishwasher" (the whole order said anew); "the same for all the others"
# (which buildings?); "tv off, and close the fridge" (a note of a state, then an order: two orders).
_FUNCTION = {"to", "the", "a", "an", "when", "whenever", "if", "and", "or", "at", "in", "on", "into", "onto", "so",
"then",
             "take", "put", "its", "their", "it", "them", "is", "are", "calls", "rings", "of", "from", "for", "with",
             "okay",
             "ok", "well", "yeah", "like", "um", "uh"}


def _just(m: re.Match) -> str:
    """'the tv, the radio, no, just the radio': the one kept of the two, where it is one of them."""
    if m.group(5) in (m.group(1), m.group(3)):
        return f"the {m.group(5)}{m.group(4) or ''}"
    return m.group(0) + " unclearpick"  # ("the fridge, the closet, no, just the cabinet": which one it replaces)


def _order_anew(m: re.Match) -> str:
    """', no, the plate in the dishwasher' after a 'put' order: that order taken back, this one said."""
    start = max(m.string.rfind(c, 0, m.start()) for c in ".!?;\n")
    said = m.string[start + 1:m.start()].split()
    return ". never mind, put " if said and said[0] in ("put", "pop", "stick", "place", "move") else m.group(0)


_SUBS = ((r"\s*,?\s*(?:or\s*,?\s*)?(?:better yet|better still|even better|or better|better)\s*,?\s+(?=(?:to |the )?\w)",
          ", no, "),
         (r"\b([a-z]+)\s*,\s*(?:err+|erm+|um+|uh+|uhm+|eh+|ah+)\s*,\s*",
          lambda m: m.group(1) + (" " if m.group(1) in _FUNCTION else ", no, ")),  # ("to, um, green": no name before)
         (r"\s*(?:[-,;]|\s-)\s*(?:typo|sorry|oops|whoops|my bad)\s*[,:]?\s*i meant\s+", ", no, "),
         (r"(?<=[a-z])\s*\*\s*(?=[a-z])", ", no, "),
         (r"\b(?:the )?([a-z]+)(,| and| or) (?:the )?([a-z]+)( calls| rings| phones)?\s*,?\s*(?:no|well|actually"
          r"|sorry|wait)"
          r"\s*,?\s*(?:just|only) (?:the )?([a-z]+)(?: really| then| please)?\b", _just),
         (r",\s*no\s*,\s*(?=(?:the|my) [a-z]+(?: [a-z]+)? (?:in|into|on|onto|inside) (?:the|my) )", _order_anew),
         (r"\s*,?\s*\b(?:and )?(?:the same|likewise|same|do that|do the same|same deal|same goes)(?: thing)? (?:"
          r"for|with|"
          r"applies to|goes for|to) (?:all|every|each|any|everyone|everybody|the others|the rest)\b[^.!?;]*",
          " allbuildings"),
         (r",?\s*\bor any other (?:building|one|shop|place)\b,?", " allbuildings "),
         (r"(^|[.!?]\s*)((?:the )?[a-z]+(?: [a-z]+)?) (on|off|open|closed|shut)( please| now| pls)?\s*(?:,\s*(?:"
          r"and|then|and "
          r"then)|\s+-|\s*;)\s+(?=(?:while you're at it,? )?(?:close|open|shut|turn|switch|put|take|move|bring|"
          r"pop|stick)\b)",
          r"\1\2 \3\4. "),
         ) + _SUBS

# Session 23: an order with its condition after it, then ", and" another order ("turn off the radio
# if the tv is on, and close the fridge"): the condition is the first order's alone, so the second
# is a sentence of its own.
_ORDER_VERB = r"(?:close|open|shut|turn|switch|put|take|move|bring|pop|stick|kill|start)"
_SUBS = ((r"(^|[.!?;]\s*)((?:please |pls |can you |could you )?" + _ORDER_VERB + r"\b[^.!?;,]*?"
          r"\b(?:if|when|whenever|once|while|as soon as)\b(?![^.!?;,]*\b(?:it|they|them|its|their)\b)[^.!?;,]*?),\s*"
          r"(?:and|then|and then|also|plus)\s+(?=(?:please |also )?" + _ORDER_VERB + r"\b)", r"\1\2. "),
         ) + _SUBS  # ("Put the mug in the sink if it's on the desk, and ...": whose place 'it' is, refused)

# Session 23: "put the apple in the fridge after opening it" (the opening first).
_SUBS = ((r"\b((?:put|pop|stick|place|load)\b[^.!?;,]*?\b(?:in|into|inside) (?:the )?([a-z]+(?: machine)?))\s*,?\s*"
          r"(?:after (?:opening|you open|you've opened|you have opened)|having opened|once you've opened) (?:it|that)"
          r"(?: first)?\b", r"open the \2, then \1"),
         ) + _SUBS

# Session 23: "Make sure the tv is off and the radio is on": two things, each with its own state (the
# states would otherwise be read for both).
_SUBS = ((r"\b(make sure|ensure|see that|check that|be sure)( that)? (the [a-z]+(?: [a-z]+)?) (is|are) (on|off|"
          r"open|closed|"
          r"shut) and (the [a-z]+(?: [a-z]+)?) (is|are) (on|off|open|closed|shut)\b",
          lambda m: m.group(0) if m.group(5) == m.group(8) else
          f"{m.group(1)} {m.group(3)} {m.group(4)} {m.group(5)}, and "
          f"{m.group(1)} {m.group(6)} {m.group(7)} {m.group(8)}"),
         (r"\b(the [a-z]+(?: [a-z]+)?) (should|must|needs to|has to) be (on|off|open|closed|shut) and (the [a-z]"
          r"+(?: [a-z]+)?) "
          r"(should|must|needs to|has to) be (on|off|open|closed|shut)\b", r"\1 \2 be \3. \4 \5 be \6"),
         ) + _SUBS

# Session 23: "... So does the book." (the order before, for another thing), "The mug as well, and then
# close the cabinet." (a fragment, then an order of its own).
_SUBS = ((r"(^|[.!?]\s*)(?:and )?so (?:does|do|should|must|is|are) (the [a-z]+(?: [a-z]+)?|my [a-z]+(?: [a-z]+)?)\s*"
          r"(?=[.!]|$)", r"\1and \2 too"),
         (r"(^|[.!?]\s*)((?:and )?(?:the|my) [a-z]+(?: [a-z]+)? (?:as well|too|also))\s*,\s*(?=(?:and |then |and then )"
          r"(?:close|open|shut|turn|switch|put|take|move|bring|pop|stick)\b)", r"\1\2. "),
         ) + _SUBS

# Session 23: "the mug on the desk and the plate on the bed, both in the sink" (where each is, then one
# place for both), "if it's not the case that the tv is on" (the state, negated).
_SUBS = ((r"(^|[.!?]\s*)(?:the |my )([a-z]+) (on|in) (?:the |my )([a-z]+(?: [a-z]+)?),? and (?:the |my )([a-z]+) "
          r"(on|in) "
          r"(?:the |my )([a-z]+(?: [a-z]+)?),\s*(?:please )?(?:put |pop |stick )?(?:them both|both of them|both|them|"
          r"the pair of them)\s+((?:back )?(?:in|into|on|onto|inside|to) (?:the |my )?[a-z]+(?: [a-z]+)?)",
          r"\1the \2 \3 the \4 goes \8. the \5 \6 the \7 goes \8"),
         (r"\b(?:it's|it is|its) not (?:the case|true) that (the [a-z]+(?: [a-z]+)?) (is|are) ", r"\1 \2 not "),
         ) + _SUBS

# Session 23, a second round of blind sets: "Close everything that's open: the fridge, ..." (the list
# says which; the state said of them is the one to undo), a note's label ("Carer note 14/3:"), "quick
# list for you:", "turn off and close the microwave" (two verbs, one thing), "are needed at black",
# "I'd appreciate it if white's goods got taken to purple", "to green and not to blue", "That's the
# whole job.", ", and take green's to purple when green calls" (an order with its own condition after).
_SUBS = ((r"\b(?:everything|all|anything|whatever|the things|the ones|all the things)(?: that(?:'s| is| are|'ve "
          r"been| have "
          r"been| has been)| which (?:is|are))? (?:been )?(?:left )?(?:open|on|off|closed|shut|running)\s*:", "these:"),
         (r"(^|[.!?\n]\s*)(?:[a-z]+ )?(?:note|notes|handover|memo)(?: \d{1,2}[/.-]\d{1,2}(?:[/.-]\d{2,4})?)?\s*:\s*",
          r"\1"),
         (r"(^|[.!?\n,]\s*)(?:a |here's a |here is a )?(?:quick |short |little )?(?:list|to-?do list|jobs|chores)"
          r"(?: for you| for today| for the robot)?\s*:", r"\1"),
         (r"(^|[.!?,;]\s*|\b(?:please|pls|just|then|you|and) )(turn|switch) (off|on) and (close|shut|open) "
          r"(the [a-z]+(?: [a-z]+)?)", r"\1\2 \3 \5 and \4 it"),  # (an order's start: not "it is open and turn ...")
         (r"(^|[.!?,;]\s*|\b(?:please|pls|just|then|you|and) )(close|shut|open) and (turn|switch) (off|on) "
          r"(the [a-z]+(?: [a-z]+)?)", r"\1\2 \5 and \3 it \4"),
         (r"\b(?:are|is) (?:needed|wanted|required|expected|due) (?:at|over at|in) ", "go to "),
         (r"\b(?:got|get|gets) (?:taken|sent|delivered|brought|moved|shipped|dropped|carried) (?:over )?to\b", "go to"),
         (r"(\bto (?:the )?(?:" + _C + r")(?: building)?)\s*,?\s*(?:and |but )?not (?:to|at) (?:the )?(?:" + _C +
          r")(?: building)?\b", r"\1"),
         (r"(?:[.!]\s*|\s+)(?:that's|that is|thats) the (?:whole|entire) (?:job|thing|lot|deal)\s*[.!]*\s*$", "."),
         (r",\s*and\s+(?=(?:take|bring|deliver|haul|carry|run|drive|ship|send|move)\b[^.!?;,]*\b(?:when|whenever|"
          r"if|once)"
          r"\b)", ". "),
         ) + _SUBS

# Session 23, a second round of blind sets, more: whom an order is for ("for grandad", "for Dad"),
# "Dad's phone" (the phone), "Yes, the cabinet." before the order it answers for, a rule's ordinal
# ("Second, when red calls, ..."), ", same as last week", "the goods are for the purple shop", ", but
# if blue calls, ..." (a rule of its own), "instead of orange" after the place said.
_FAMILY = (r"(?:grandad|granddad|grandpa|grandma|granny|gran|nan|nana|mum|mom|mummy|dad|daddy|mother|father|the kids|"
           r"the children|the grandchildren|the grandkids|the baby|my (?:wife|husband|son|daughter|partner))")
_SUBS = ((r"\s+for (?:my |your |our )?" + _FAMILY + r"(?=\s*(?:[,.!?]|$|pls\b|please\b|thanks\b|ta\b))", ""),
         (r"\b" + _FAMILY + r"'s (phone|mobile|mug|cup|book|towel|plate|apple|remote|paper|newspaper|laptop|computer|"
          r"radio|tv|telly)\b", r"the \1"),
         (r"^\s*(?:yes|yeah|yep|yup)\s*,?\s*(?:the |my )?[a-z]+(?: [a-z]+)?\s*[.!]\s+(?=(?:please |pls )?(?:put|"
          r"take|turn|"
          r"switch|close|open|shut|move|bring|pop|stick)\b)", ""),
         (r"(^|[.!?]\s*)(?:first(?:ly)?|second(?:ly)?|third(?:ly)?|fourth(?:ly)?|next|and finally|finally|"
          r"lastly)\s*,\s*"
          r"(?=(?:when|whenever|if|once|should)\b)", r"\1"),
         (r"\s*,\s*(?:same as|just like|like) (?:last week|last time|before|usual|always|ever|yesterday|normal)\b",
          ""),
         (r"\b(goods|stuff|parcels|boxes|load|things|deliveries|packages)(?: are| is) for (?:the )?"
          r"(?=(?:" + _C + r")\b)",
          r"\1 go to "),
         (r",\s*but\s+(?=(?:if|when|whenever|once) (?:the )?(?:" + _C + r")\b)", ". "),
         (r"(\bto (?:the )?(?:" + _C + r")(?: building)?)\s*,?\s*instead of (?:the )?(?:" + _C + r")(?: building)?\b",
          r"\1"),
         ) + _SUBS

# Session 23: "Change of plan:" before the rule that replaces an old one, "The purple lot want their
# stuff at yellow".
_SUBS = ((r"(^|[.!?]\s*)(?:a )?(?:change of plan|new plan|update|small change|quick change)s?\s*[:!,-]\s*"
          r"(?=(?:when|whenever|if|once|from now on)\b)", r"\1"),  # (before a bare order it is a correction)
         (r"\b(?:the )?(" + _C + r")(?: lot| people| folks| shop| building| guys)? (?:want|wants|need|needs|would like|"
          r"'d like) (?:their|its) (?:stuff|goods|parcels|boxes|things|deliveries) (?:at|to|taken to|sent to|"
          r"delivered to|"
          r"over at|dropped at|dropped off at) ", r"\1's goods go to "),
         ) + _SUBS

# Session 23: "can u" (a text's "you").
_SUBS = ((r"\b(can|could|would|will|do|did|are|have|thank) u\b", r"\1 you"),
         ) + _SUBS

# Session 23: where the writer goes, before the order ("I'm heading up to bed, so could you ..."), and
# who writes from a house number ("it's Pat from number 4").
_SUBS = ((r"(^|[.!?]\s*)(?:i'm|im|i am|we're|we are) (?:going|off|heading)(?: up| out)? (?:to bed|to sleep|upstairs|"
          r"to work|home)\s*,?\s*(?:so\s*,?\s*)?"
          r"(?=(?:could|can|would|will|please|pls|turn|switch|close|open|put|take)\b)",
          r"\1"),
         (r"((?:^|[.!?]\s*)(?:hi|hello|hey|hiya)\s*,?\s*)(?:this is|it is|it's|its) [a-z]+ (?:from|at) (?:number|no\.?|"
          r"flat|house) \d+\s*[.,!]\s+(?=\S)", r"\1"),
         ) + _SUBS
