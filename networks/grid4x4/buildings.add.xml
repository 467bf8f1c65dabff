<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="green" lane="A0A1_0" startPos="85.32" endPos="110.32" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="green_poi" type="building" color="0,160,0" x="13.60" y="113.02" width="14" height="14" layer="5"/>
    <parkingArea id="red" lane="D2D3_0" startPos="85.32" endPos="110.32" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="red_poi" type="building" color="220,0,0" x="613.60" y="517.02" width="14" height="14" layer="5"/>
    <parkingArea id="blue" lane="B1C1_0" startPos="83.52" endPos="108.52" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="blue_poi" type="building" color="0,0,220" x="315.22" y="210.40" width="14" height="14" layer="5"/>
    <parkingArea id="yellow" lane="C3B3_0" startPos="83.52" endPos="108.52" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="yellow_poi" type="building" color="230,200,0" x="308.78" y="613.60" width="14" height="14" layer="5"/>
</additional>
