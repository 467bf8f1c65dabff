<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="green" lane="A0A1_0" startPos="85.32" endPos="110.32" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="green_poi" type="building" color="0,160,0" x="13.60" y="113.02" width="14" height="14" layer="5"/>
    <parkingArea id="red" lane="E3E4_0" startPos="85.32" endPos="110.32" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="red_poi" type="building" color="220,0,0" x="813.60" y="717.02" width="14" height="14" layer="5"/>
    <parkingArea id="blue" lane="B2C2_0" startPos="83.52" endPos="108.52" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="blue_poi" type="building" color="0,0,220" x="315.22" y="410.40" width="14" height="14" layer="5"/>
    <parkingArea id="yellow" lane="D0E0_0" startPos="85.32" endPos="110.32" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="yellow_poi" type="building" color="230,200,0" x="717.02" y="10.40" width="14" height="14" layer="5"/>
    <parkingArea id="white" lane="C4B4_0" startPos="83.52" endPos="108.52" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="white_poi" type="building" color="255,255,255" x="308.78" y="813.60" width="14" height="14" layer="5"/>
    <parkingArea id="black" lane="A3A2_0" startPos="83.52" endPos="108.52" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="black_poi" type="building" color="20,20,20" x="10.40" y="508.78" width="14" height="14" layer="5"/>
    <parkingArea id="orange" lane="D2D3_0" startPos="83.52" endPos="108.52" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="orange_poi" type="building" color="255,140,0" x="613.60" y="515.22" width="14" height="14" layer="5"/>
    <parkingArea id="purple" lane="B1B0_0" startPos="83.52" endPos="108.52" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="purple_poi" type="building" color="140,0,160" x="210.40" y="108.78" width="14" height="14" layer="5"/>
</additional>
