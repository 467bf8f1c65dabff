"""Session 22: messages as they arrive (fillers, an addressee with no comma, courtesies, sign-offs,
a reason after the comma), several things found at one place, a state the scene says already
holds, where 'it' is said after the order, corrections said without stops, goods told apart by how
they are, and delivery notes ('white's go to black', 'orange -> yellow whenever orange rings').
The sentences are variations written for these tests; each kind has neighbours that must stay
refused or read otherwise."""

from __future__ import annotations

import pytest

from exrap_drive.errors import GroundingError
from tests.core.instruction_set import pairs


@pytest.mark.parametrize("world,text,want", [
    # several things found at one place: each thing's task has the place as its condition
    ("home", "The mug and the plate are in the sink. Put the mug in the cabinet and the plate in the dishwasher.",
     [("mug inside sink", "mug inside cabinet"), ("plate inside sink", "plate inside dishwasher")]),
    ("home", "There's a book and a towel on the bed. Put the book on the shelf.",
     [("book on bed", "book on bookshelf")]),
    ("home", "There's a mug and a plate in the sink. Put the mug in the cabinet and close the fridge.",
     [("mug inside sink", "mug inside cabinet"), ("fridge is open", "fridge is closed")]),
    ("home", "There's a mug and a plate in the sink. Put the mug in the cabinet and the plate too.",
     [("mug inside sink", "mug inside cabinet"), ("plate inside sink", "plate inside cabinet")]),
    # ... and 'the other one' is the other of the two
    ("home", "There's a mug and a plate in the sink. Put the mug in the cabinet. The other one goes in the dishwasher.",
     [("mug inside sink", "mug inside cabinet"), ("plate inside sink", "plate inside dishwasher")]),
    ("home", "The book and the paper are both on the bed. Put the paper on the desk and put the other one back.",
     [("paper on bed", "paper on desk"), ("book on bed", "book on bookshelf")]),
    # a scene that says a state, before an order on the same thing, is its condition
    ("home", "The fridge is open. Close it please.", [("fridge is open", "fridge is closed")]),
    ("home", "The radio's still on. Switch it off.", [("radio is on", "radio is off")]),
    ("home", "The tv is off. Turn off the radio.", [("radio is on", "radio is off")]),
    # a story of who left the thing there, before the order
    ("home", "My son left his book on the bed. Put it on the shelf.", [("book on bed", "book on bookshelf")]),
    ("home", "So my aunt came round for lunch and of course left her plate on the sofa. Pop it in the sink?",
     [("plate on sofa", "plate inside sink")]),
    ("home", "Someone dumped a towel on the desk. Put it in the washing machine.",
     [("towel on desk", "towel inside washingmachine")]),
    # where 'it' is, said after the order's comma, or with 'it' left out
    ("home", "Put the paper on the desk, it's on the sofa.", [("paper on sofa", "paper on desk")]),
    ("home", "put my book on the shelf pls its on the bed lol", [("book on bed", "book on bookshelf")]),
    ("home", "Put the mug in the sink, it is on the kitchen table.", [("mug on kitchentable", "mug inside sink")]),
    # corrections with no stop before them, after an em dash, or 'wait no' starting a sentence
    ("home", "switch on the tv wait no the radio switch on the radio", [("radio is off", "radio is on")]),
    ("home", "Turn on the radio. Wait no, turn on the computer.", [("computer is off", "computer is on")]),
    ("home", "Close the closet\u2014sorry, the cabinet.", [("cabinet is open", "cabinet is closed")]),
    ("home", "Close the fridge. Sorry, I mean close the microwave.", [("microwave is open", "microwave is closed")]),
    # fillers, an addressee with no comma, sign-offs and courtesies
    ("home", "okay robot um close the dishwasher", [("dishwasher is open", "dishwasher is closed")]),
    ("home", "robot turn the computer off", [("computer is on", "computer is off")]),
    ("home", "bruh the radio's been on all day just turn it off", [("radio is on", "radio is off")]),
    ("home", "If the stove is on, switch it off. Thx, Mum", [("stove is on", "stove is off")]),
    ("home", "Close the cabinet. - Grandma", [("cabinet is open", "cabinet is closed")]),
    ("home", "Please close the closet.\nWarm regards,\nJ. Okafor", [("closet is open", "closet is closed")]),
    ("home", "I do hope you are keeping well. Please switch the radio on.", [("radio is off", "radio is on")]),
    ("home", "Hope your week's going ok! Turn off the computer please.", [("computer is on", "computer is off")]),
    ("home", "When you get a sec: if the fridge is open, close it.", [("fridge is open", "fridge is closed")]),
    ("home", "Can you turn the tv off? anyway talk later", [("tv is on", "tv is off")]),
    ("home", "Quick list before I go:\n- close the fridge\n- radio off",
     [("fridge is open", "fridge is closed"), ("radio is on", "radio is off")]),
    # a reason after the comma that names nothing of the world
    ("home", "close the closet, the dog keeps sleeping in there", [("closet is open", "closet is closed")]),
    ("home", "Switch the radio off, the noise is giving me a headache.", [("radio is on", "radio is off")]),
    # a line that opens with 'if' and holds its own order is no heading over the next lines
    ("drive", "1) if red rings its stuff goes to blue\n2) same for white",
     [("red is calling", "goods_red at blue"), ("white is calling", "goods_white at blue")]),
    ("home", "If the tv is on\n- turn it off\n- close the fridge", [("tv is on", "tv is off and fridge is closed")]),
    # delivery: fillers, "em", a list of three callers, goods to send, last words
    ("drive", "so yeah like if the black one rings um take the stuff to the white one",
     [("black is calling", "goods_black at white")]),
    ("drive", "when green calls take em to red", [("green is calling", "goods_green at red")]),
    ("drive", "If yellow, purple or white calls, their goods go to black.",
     [("yellow is calling", "goods_yellow at black"), ("purple is calling", "goods_purple at black"),
      ("white is calling", "goods_white at black")]),
    ("drive", "Whenever orange has parcels ready for pickup, take them to blue.",
     [("orange is calling", "goods_orange at blue")]),
    ("drive", "When white calls, white's goods go to red. Nothing else.", [("white is calling", "goods_white at red")]),
    ("drive", "black calls = their boxes to green, no cap", [("black is calling", "goods_black at green")]),
    ("drive", "when blue rings take its stuff to red. gotta go", [("blue is calling", "goods_blue at red")]),
    # delivery notes
    ("drive", "blue's goods go to red whenever blue calls; green's go to white whenever green calls.",
     [("blue is calling", "goods_blue at red"), ("green is calling", "goods_green at white")]),
    ("drive", "Don't forget: purple -> black whenever purple rings.", [("purple is calling", "goods_purple at black")]),
    ("drive", "Updated routes:\n- red -> yellow when red calls\n- white -> green when white calls",
     [("red is calling", "goods_red at yellow"), ("white is calling", "goods_white at green")]),
    ("drive", "Rule 3: when orange calls, take its goods to green.", [("orange is calling", "goods_orange at green")]),
    ("drive", "Tell the driver: when black calls, black's stuff goes to purple.",
     [("black is calling", "goods_black at purple")]),
    ("drive", "When red rings, you're bringing their parcels to white.", [("red is calling", "goods_red at white")]),
    ("drive", "Whatever green sends goes to orange when it calls.", [("green is calling", "goods_green at orange")]),
    ("drive", "Yellow's calls are for blue now.", [("yellow is calling", "goods_yellow at blue")]),
    ("drive", "It would help loads if you took red's boxes to green when red rings.",
     [("red is calling", "goods_red at green")]),
    ("drive", "black keeps calling. from now on when they call, their stuff goes to white.",
     [("black is calling", "goods_black at white")]),
    # a correction after a question, with 'instead', 'leave the X', or a reason before the new order
    ("home", "Can you close the cabinet? Actually no, close the closet.", [("closet is open", "closet is closed")]),
    ("home", "Could you put the plate in the sink? Hmm, actually no, put it in the dishwasher instead.",
     [("plate not inside dishwasher", "plate inside dishwasher")]),
    ("home", "Put the towel in the closet. Actually no, it's dirty, put it in the washing machine.",
     [("towel not inside washingmachine", "towel inside washingmachine")]),
    ("home", "Switch the radio on. Actually leave the radio, switch the tv on instead.", [("tv is off", "tv is on")]),
    # where a thing is, said as whose it is or as what a place has on it
    ("home", "the plate on the sofa is mine, just put it in the sink", [("plate on sofa", "plate inside sink")]),
    ("home", "The bed has a towel on it. Put it in the closet.", [("towel on bed", "towel inside closet")]),
    # the writer's story before the first comma, the writer's own remarks
    ("home", "I was working, the plate's still on the desk, can you put it in the sink",
     [("plate on desk", "plate inside sink")]),
    ("home", "I'm not very good with these machines. Turn off the computer please.",
     [("computer is on", "computer is off")]),
    ("home", "Close the closet please. My eyes are not what they were.", [("closet is open", "closet is closed")]),
    # delivery: formal and spoken forms of a call, of the goods, of the destination
    ("drive", "All parcels from the Blue building are to be delivered to the Yellow building upon receipt of a "
              "pickup request from Blue.", [("blue is calling", "goods_blue at yellow")]),
    ("drive", "Consignments originating from the red building shall be taken to white whenever red submits a "
              "pickup request.", [("red is calling", "goods_red at white")]),
    ("drive", "Let's be clear: when green calls, green's goods go to black.", [("green is calling",
                                                                               "goods_green at black")]),
    ("drive", "Anything purple sends when it calls goes to red.", [("purple is calling", "goods_purple at red")]),
    ("drive", "So whenever white calls, yellow it is.", [("white is calling", "goods_white at yellow")]),
    ("drive", "When black calls take its goods to blue. Hang on, to red, not blue.", [("black is calling",
                                                                                      "goods_black at red")]),
    ("drive", "Blue's to white when blue calls, white's to orange when white calls.",
     [("blue is calling", "goods_blue at white"), ("white is calling", "goods_white at orange")]),
    ("drive", "When orange calls, don't keep its stuff waiting; get it to green.", [("orange is calling",
                                                                                    "goods_orange at green")]),
    ("drive", "Purple has started sending stuff, so when purple calls take its goods to blue.",
     [("purple is calling", "goods_purple at blue")]),
    # a scene run into its order with no stop, a correction with the reason before the new order
    ("home", "the towel is on the sofa again put it where it lives please", [("towel on sofa", "towel inside closet")]),
    ("home", "the mug is on the desk put it in the sink", [("mug on desk", "mug inside sink")]),
    ("home", "if the mug is on the desk put it in the sink", [("mug on desk", "mug inside sink")]),
    ("home", "Put the mug in the sink \u2014 no hang on, it's clean, put it in the cabinet.",
     [("mug not inside cabinet", "mug inside cabinet")]),
    # who writes, said as 'X here' or 'this is X speaking'
    ("drive", "Blue here. When we call, take our goods to white.", [("blue is calling", "goods_blue at white")]),
    ("drive", "hi its sam at orange. when we ring take the stuff to the red building",
     [("orange is calling", "goods_orange at red")]),
    ("home", "robot this is maria speaking switch the computer on please", [("computer is off", "computer is on")]),
    # formal lead-ins and last words
    ("drive", "Dear Sir or Madam, Please note that, whenever the Red building places a call, its goods are to be "
              "delivered to the Blue building. Kind regards, P. Ndlovu, Logistics Lead", [("red is calling",
                                                                                          "goods_red at blue")]),
    ("drive", "Please be advised that, with immediate effect, calls from Green are to be serviced by delivering "
              "Green's goods to the Orange premises.", [("green is calling", "goods_green at orange")]),
    ("drive", "For the last time: when black calls, black's goods go to red.", [("black is calling",
                                                                                 "goods_black at red")]),
    ("drive", "Third time I'm telling you this: when white rings, white's stuff goes to blue.",
     [("white is calling", "goods_white at blue")]),
    ("drive", "I confirm that, should Orange call, its goods are to be taken to Yellow.",
     [("orange is calling", "goods_orange at yellow")]),
    ("drive", "When purple calls, purple's goods go to green. Simple as that.", [("purple is calling",
                                                                                  "goods_purple at green")]),
    ("home", "Morning. 1) Shut the cabinet. 2) Turn the tv off. Thanks, K.",
     [("cabinet is open", "cabinet is closed"), ("tv is on", "tv is off")]),
    ("home", "Put the plate in the cabinet please. Thank you very much.", [("plate not inside cabinet",
                                                                            "plate inside cabinet")]),
    # a non-native 'him' for a thing, an order with its thing left out, a purpose or a reason after it
    ("home", "The book is in fridge. Please put him on bookshelf.", [("book inside fridge", "book on bookshelf")]),
    ("home", "Mug left in the sink, please put away.", [("mug inside sink", "mug inside cabinet")]),
    ("home", "If the fridge is open, please close. If is closed, no problem.", [("fridge is open",
                                                                                  "fridge is closed")]),
    ("home", "If the washing machine is closed please open it so the towel can dry.",
     [("washingmachine is closed", "washingmachine is open")]),
    ("home", "Could you put the apple on the kitchen table? It'll keep better.",
     [("apple not on kitchentable", "apple on kitchentable")]),
    ("home", "Please, the radio, make it on. Tomorrow I have interview.", [("radio is off", "radio is on")]),
    ("home", "Can you open the closet so I can see what's in it? Long story.", [("closet is closed",
                                                                                 "closet is open")]),
    # a story of the thing moved, a statement said with '??', a face
    ("home", "someone moved my phone to the bed?? put it back on the desk",
     [("cellphone on bed", "cellphone on desk")]),
    ("home", "Found the remote on the bed, can you put it on the coffee table.",
     [("remotecontrol on bed", "remotecontrol on coffeetable")]),
    ("home", "omg \U0001F62D close the fridge", [("fridge is open", "fridge is closed")]),
    # a dispatcher's message: a reason after the comma, apologies and stories, rules and recaps, a memo
    ("drive", "If the white building calls, their goods to blue please, we're expecting them.",
     [("white is calling", "goods_white at blue")]),
    ("drive", "Sorry about the mix-up yesterday, our fault. Going forward, when red rings, please take our goods to "
              "black.", [("red is calling", "goods_red at black")]),
    ("drive", "I am FURIOUS. Last week our parcels went to white. For the last time: when green calls, green's goods "
              "go to orange. Is that so hard??", [("green is calling", "goods_green at orange")]),
    ("drive", "Alright kid, golden rule of the job: black buzzes, you take black's stuff to yellow.",
     [("black is calling", "goods_black at yellow")]),
    ("drive", "Day three, kid. Quick recap because you mixed them up: purple's goods go to red when purple calls.",
     [("purple is calling", "goods_purple at red")]),
    ("drive", "All drivers are reminded that, upon a call from Blue, Blue's goods are to be delivered to White and "
              "to no other building.", [("blue is calling", "goods_blue at white")]),
    ("drive", "MEMO\nTo: All drivers\nRe: Routing\n\n1. Upon a call from Red, convey Red's goods to Green.\n2. Upon a "
              "call from Green, convey Green's goods to Red.\n\nThis arrangement is to be followed until further "
              "notice.", [("red is calling", "goods_red at green"), ("green is calling", "goods_green at red")]),
    ("drive", "Purple and white both send to black when they call.",
     [("purple is calling", "goods_purple at black"), ("white is calling", "goods_white at black")]),
    ("drive", "if red calls take their things to blue\u2014no, green, sorry, I always mix those two up",
     [("red is calling", "goods_red at green")]),
    ("drive", "listen when orange rings dont overthink it, orange's boxes go to red.",
     [("orange is calling", "goods_orange at red")]),
    ("drive", "White's a funny one. When white rings, their goods go to green. Don't ask me why, that's just how it "
              "is.", [("white is calling", "goods_white at green")]),
    ("drive", "me again. when red buzzes send our boxes to white NOT blue. sorry for the shouting its been a week",
     [("red is calling", "goods_red at white")]),
    # where things go, listed with commas
    ("home", "the book on the bed goes on the shelf, the towel on the sofa goes in the closet",
     [("book on bed", "book on bookshelf"), ("towel on sofa", "towel inside closet")]),
    # who writes and how they are, before the order
    ("home", "Hello, this is Edith. Switch the radio off please.", [("radio is on", "radio is off")]),
    ("drive", "Hi, it's Omar from dispatch. When white calls, take its goods to red.",
     [("white is calling", "goods_white at red")]),
    ("home", "I'm running late from work and the kitchen is a mess. Close the fridge.",
     [("fridge is open", "fridge is closed")]),
    ("drive", "I'm so sorry to bother you. If green rings, take its stuff to black.",
     [("green is calling", "goods_green at black")]),
    ("drive", "Morning driver, new week, new routes. When yellow calls, take its goods to red.",
     [("yellow is calling", "goods_yellow at red")]),
    ("home", "And whoever left the radio on, ugh, turn it off.", [("radio is on", "radio is off")]),
    ("drive", "Per our agreement, parcels from the Red building go to the Blue building whenever Red calls.",
     [("red is calling", "goods_red at blue")]),
    ("drive", "oh hope the van's running ok. when purple rings, their goods go to white.",
     [("purple is calling", "goods_purple at white")]),
    # an order asked after its scene, with 'where it belongs' in it: an order, not a statement of where
    # the thing belongs (which dropped it)
    ("home", "The book's on the bed again, could you put it back where it goes? And if the fridge's open, shut it.",
     [("book on bed", "book on bookshelf"), ("fridge is open", "fridge is closed")]),
    # a condition said with no comma before its order, which has a comma of its own
    ("home", "if the closet is open shut it, and turn off the radio", [("closet is open",
                                                                        "closet is closed and radio is off")]),
    ("home", "if the towel is on the sofa put it away, then close the fridge",
     [("towel on sofa", "towel inside closet and fridge is closed")]),
    # waiting for a state is its condition
    ("home", "wait for the radio to be off, then turn on the tv", [("radio is off", "tv is on")]),
    ("home", "wait for me to shut the fridge and then switch the computer off", [("fridge is closed",
                                                                                  "computer is off")]),
])
def test_session22_reads(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want


@pytest.mark.parametrize("world,text", [
    # a scene that says the goal already holds
    ("home", "The tv is off. Turn it off."),
    ("home", "The cabinet's already closed. Close it."),
    ("home", "The book and the paper are on the desk. Put the paper in the sink and the book on the desk."),
    # several things at one place, and an 'it' or a relative place that picks none of them
    ("home", "The book and the paper are on the desk. Put it on the bed."),
    ("home", "The remote's next to my phone on the desk. Bring it to the sofa."),
    ("home", "There's a mug and a plate in the sink. Put the other one in the dishwasher."),
    # an order spoken to someone else
    ("home", "Kids, turn off the tv!"),
    ("home", "Dave: close the fridge"),
    ("home", "Hey kids, put the book back."),
    # a thing brought to a person
    ("home", "Bring me the remote, I'm on the couch."),
    ("home", "Could you get me my phone from the bed?"),
    # goods told apart by how they are
    ("drive", "When red calls, take the heavy boxes to blue and leave the light ones."),
    ("drive", "When black calls and the parcels are light, take them to white."),
    ("drive", "When green calls, take its fragile stuff to yellow."),
    ("drive", "Take the really big parcels to blue when red calls."),
    # a condition that is only its thing, with the verb it could have taken as the order's
    ("home", "if the closet stay open you shut it"),
    ("home", "When the fridge, keep it shut."),
    # found by a black-box hunt at 2bbc22a, read there as orders
    ("home", "my husband always leaves the radio on"),  # a habit
    ("home", "the kids usually put the mug on the sofa"),
    ("home", "I asked Anna to shut the closet"),  # an order given to someone else
    ("home", "let Grandpa turn the radio off"),
    ("drive", "the other van takes white's goods to red when it calls"),
    ("drive", "when the shop next to green calls, take its goods to white"),  # a building named by its neighbour
    ("drive", "when white calls, take its goods to red and collect the empty boxes"),  # a step no skill does
    ("home", "if the plate is yours put it in the sink"),  # how a thing is, which no one observes
    ("home", "if the towel is wet, put it in the washing machine"),
    ("home", "put the book inside the bed"),  # inside a place things go on
    ("home", "put the plate in the dishwasher on the table"),  # a second place that names none
    ("home", "I must close the fridge"),  # the writer's own duty
    ("home", "switch off the computer and the tv, well, not the tv"),  # a list taken back in part
    ("drive", "when green calls, take its goods to black. and white?"),  # a question after the order
    # a remark after the comma ends at a step no skill does, which stays to be refused
    ("drive", "When green calls, take its goods to red, we're expecting them and then go home"),
    # a taking back that reads as a remark about the writer
    ("home", "Switch on the radio. My request was cancelled."),
])
def test_session22_refused(request, world, text):
    assert pairs(request.getfixturevalue(world), text) is None


@pytest.mark.parametrize("world,text,want", [
    # neighbours read as before
    ("home", "The kids, bless them, left the tv on. Turn it off.", [("tv is on", "tv is off")]),
    ("home", "Sweetie, if your cup is on the couch, put it in the sink, okay?", [("mug on sofa", "mug inside sink")]),
    ("home", "If book is lying on the sofa, bring him to bookshelf.", [("book on sofa", "book on bookshelf")]),
    ("home", "Turn off the tv. Thanks, and close the fridge.", [("tv is on", "tv is off"), ("fridge is open",
                                                                                          "fridge is closed")]),
    ("home", "Turn off the tv. Cheers, close the fridge too.", [("tv is on", "tv is off"), ("fridge is open",
                                                                                           "fridge is closed")]),
    ("home", "Give me a hand and put the book on the shelf.", None),
    ("home", "I hope you can turn off the radio.", [("radio is on", "radio is off")]),
    ("drive", "Orange is a new customer. Whenever they give us a shout, their goods go to yellow.",
     [("orange is calling", "goods_orange at yellow")]),
    ("drive", "Purple has a big shipment going out today. When they call, it goes to orange.",
     [("purple is calling", "goods_purple at orange")]),
    ("drive", "purple has goods to send to red whenever they call in", [("purple is calling", "goods_purple at red")]),
    ("home", "Turn off the telly, the radio and the computer \u2014 actually leave the radio, I'm listening to it",
     [("tv is on", "tv is off"), ("computer is on", "computer is off")]),
    ("home", "If the cabinet stays open, close it.", [("cabinet is open", "cabinet is closed")]),
    ("home", "I don't want the tv on. Close the fridge.", [("tv is on", "tv is off"), ("fridge is open",
                                                                                     "fridge is closed")]),
    ("drive", "When red calls, red's goods go to white.", [("red is calling", "goods_red at white")]),
    ("home", "apple on the couch again?? if so bung it in the fridge pls", [("apple on sofa", "apple inside fridge")]),
    ("home", "\U0001F4FA off plz", [("tv is on", "tv is off")]),
    ("drive", "black calls?? take it to yellow. thats it", [("black is calling", "goods_black at yellow")]),
    ("home", "The dishwasher finished, so you can open it now.", None),
    # a purpose or a remark ends where the next order starts
    ("home", "Switch the radio off so I can sleep, and close the closet", [("radio is on", "radio is off"),
                                                                           ("closet is open", "closet is closed")]),
    ("home", "Open the washing machine so the towel can dry, then put the book on the shelf",
     [("washingmachine is closed", "washingmachine is open"), ("book not on bookshelf", "book on bookshelf")]),
    ("home", "sorry for the shouting and open the cabinet", [("cabinet is closed", "cabinet is open")]),
    ("home", "Tomorrow I have work so switch on the alarm clock.", [("alarmclock is off", "alarmclock is on")]),
    ("home", "is the fridge open?? close it", [("fridge is open", "fridge is closed")]),  # a question, kept one
    ("home", "It is on. Turn it off.", None),  # ('it is on' is no one's name)
    ("home", "It's open, close it.", None),
    ("home", "close the fridge, it stays open.", None),  # ('it stays open': no goal of the order's)
])
def test_session22_neighbours(request, world, text, want):
    assert pairs(request.getfixturevalue(world), text) == want


@pytest.mark.parametrize("world,text,cause", [
    ("home", "The fridge is closed. Close it.", "the goal already holds"),
    ("home", "Kids, turn off the tv!", "an order spoken to someone other than the robot"),
    ("drive", "When red calls, take its fragile goods to blue.", "does not tell goods apart"),
    ("home", "Bring me the mug.", "brought to a person"),
])
def test_session22_refusals_name_the_cause(request, world, text, cause):
    with pytest.raises(GroundingError) as err:
        request.getfixturevalue(world).parse(text)
    assert cause in str(err.value)
