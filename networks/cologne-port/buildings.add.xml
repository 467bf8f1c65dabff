<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="green" lane="-23648571#4_0" startPos="50.19" endPos="75.19" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="green_poi" type="building" color="0,160,0" x="52793.74" y="13367.02" width="14" height="14" layer="5"/>
    <parkingArea id="red" lane="-24528074_0" startPos="56.09" endPos="81.09" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="red_poi" type="building" color="220,0,0" x="53039.46" y="13980.04" width="14" height="14" layer="5"/>
    <parkingArea id="blue" lane="-24528340#1_0" startPos="45.28" endPos="70.28" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="blue_poi" type="building" color="0,0,220" x="52729.25" y="13830.35" width="14" height="14" layer="5"/>
    <parkingArea id="yellow" lane="23648571#5_0" startPos="41.67" endPos="66.67" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="yellow_poi" type="building" color="230,200,0" x="52792.30" y="13245.39" width="14" height="14" layer="5"/>
    <parkingArea id="white" lane="23691576#0_0" startPos="32.66" endPos="57.66" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="white_poi" type="building" color="255,255,255" x="52943.97" y="13908.44" width="14" height="14" layer="5"/>
</additional>
