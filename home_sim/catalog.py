"""The things a house can hold, and the instruction tables of the paper (tables 6 and 7)."""

from __future__ import annotations

from dataclasses import dataclass

BASE_ROOMS = ("kitchen", "livingroom", "bedroom", "bathroom")
EXTRA_ROOMS = ("office", "hallway", "diningroom")


@dataclass(frozen=True)
class Furniture:
    name: str
    rooms: tuple[str, ...]  # room types it may stand in, by preference
    surface: bool = False
    container: bool = False
    openable: bool = False
    switchable: bool = False
    description: str = ""


FURNITURE: tuple[Furniture, ...] = (
    Furniture("tv", ("livingroom",), switchable=True, description="television to watch"),
    Furniture("sofa", ("livingroom",), surface=True, description="couch to sit on"),
    Furniture("coffeetable", ("livingroom",), surface=True, description="low table by the sofa"),
    Furniture("bookshelf", ("office", "livingroom"), surface=True, description="shelf for books"),
    Furniture("desk", ("office", "bedroom"), surface=True, description="table to work at"),
    Furniture("computer", ("office", "bedroom"), switchable=True, description="computer to work on"),
    Furniture("radio", ("livingroom", "bedroom"), switchable=True, description="radio to listen to"),
    Furniture("kitchentable", ("kitchen", "diningroom"), surface=True, description="table to eat at"),
    Furniture("dishwasher", ("kitchen",), container=True, openable=True, description="machine that washes dishes"),
    Furniture("microwave", ("kitchen",), container=True, openable=True, switchable=True,
              description="oven that heats food"),
    Furniture("stove", ("kitchen",), container=True, openable=True, switchable=True, description="cooker with an oven"),
    Furniture("cabinet", ("kitchen",), container=True, openable=True, description="cupboard to store things"),
    Furniture("fridge", ("kitchen",), container=True, openable=True, description="refrigerator for food"),
    Furniture("sink", ("bathroom", "kitchen"), container=True, description="basin to wash in"),
    Furniture("washingmachine", ("bathroom",), container=True, openable=True, description="machine that washes clothes"),
    Furniture("closet", ("bedroom", "hallway"), container=True, openable=True, description="wardrobe for clothes"),
    Furniture("bed", ("bedroom",), surface=True, description="bed to sleep in"),
    Furniture("alarmclock", ("bedroom",), switchable=True, description="clock that rings to wake you"),
)


@dataclass(frozen=True)
class Movable:
    name: str
    home: tuple[str, str]  # (relation, furniture) where it belongs: "put it back"
    aliases: tuple[str, ...] = ()
    description: str = ""


MOVABLES: tuple[Movable, ...] = (
    Movable("apple", ("on", "kitchentable"), ("apples",), "fruit to eat"),
    Movable("book", ("on", "bookshelf"), ("books", "novel"), "something to read"),
    Movable("mug", ("inside", "cabinet"), ("mugs", "cup"), "cup to drink coffee from"),
    Movable("plate", ("inside", "cabinet"), ("plates", "dish", "dishes"), "dish to eat from"),
    Movable("towel", ("inside", "closet"), ("towels",), "cloth to dry yourself"),
    Movable("paper", ("on", "desk"), ("papers",), "sheet to write on"),
    Movable("remotecontrol", ("on", "coffeetable"), ("remote",), "remote for the tv"),
    Movable("cellphone", ("on", "desk"), ("phone",), "phone to call people"),
)

ALIASES = {
    "television": "tv", "couch": "sofa", "pc": "computer", "oven": "stove",
    "cupboard": "cabinet", "wardrobe": "closet", "washer": "washingmachine",
    "washing machine": "washingmachine", "coffee table": "coffeetable",
    "alarm clock": "alarmclock", "kitchen table": "kitchentable",
}

# Table 6 of the paper: the 19 continual instructions of VirtualHome (verbatim).
VIRTUALHOME_INSTRUCTIONS = (
    "If no one is watching the TV, turn it on.",
    "If you have an apple somewhere, bring it to your desk.",
    "If you see a book somewhere unorganized, bring it to the sofa.",
    "The dishwasher must always be open to dry the dishwasher.",
    "It is good for maintenance if the microwave is always open.",
    "Always leave the stove open.",
    "The mug should always be on the coffeetable.",
    "To wash dishes, place the plates in the microwave as shown.",
    "If you see towels, put them in the washingmachine.",
    "If your towel isn't stored somewhere else, put it in the closet.",
    "If your computer stays off, turn it on.",
    "If the cabinet is open, close it.",
    "If someone reads a book and doesn't tidy it up, put it back.",
    "If the stove is off, go and turn it on for preheat.",
    "Put paper on the floor or anywhere else in the cabinet.",
    "Place all visible mug in the microwave to sterilize them.",
    "If the radio is off, turn it on",
    "If someone uses a plate for washing dishes and leaves it somewhere, put it in the dishwasher.",
    "If your microwave is off, turn it on.",
)

# Table 7 of the paper: the 16 continual instructions of ALFRED (verbatim).
ALFRED_INSTRUCTIONS = (
    "If TV is off, turn it on.",
    "If you have an apple somewhere, bring it to your coffeetable.",
    "If you see a book somewhere unorganized, bring it to the sofa.",
    "It is good for maintenance if the microwave is always open.",
    "The mug should always be on the coffeetable.",
    "To wash dishes, place the plates in the microwave as shown.",
    "If your towel isn't stored somewhere else, put it in the closet.",
    "If your computer stays on, turn it off.",
    "If the cabinet is open, close it.",
    "If someone reads a book and doesn't tidy it up, put it back.",
    "Put paper on the floor or anywhere else in the cabinet.",
    "Place all visible mug in the microwave to sterilize them.",
    "If your microwave is on and spinning, turn it off.",
    "If someone uses a plate for washing dishes and leaves it somewhere, put it in the sink.",
    "If you see towels, put them in the sink.",
    "If the alarmclock is on alone, turn it off",
)

INSTRUCTION_SETS = {"virtualhome": VIRTUALHOME_INSTRUCTIONS, "alfred": ALFRED_INSTRUCTIONS}
