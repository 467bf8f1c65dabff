<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="green" lane="-10_0" startPos="67.96" endPos="92.96" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="green_poi" type="building" color="0,160,0" x="816.71" y="525.13" width="14" height="14" layer="5"/>
    <parkingArea id="red" lane="507_0" startPos="59.43" endPos="84.43" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="red_poi" type="building" color="220,0,0" x="672.47" y="1129.34" width="14" height="14" layer="5"/>
    <parkingArea id="blue" lane="-440_0" startPos="76.01" endPos="101.01" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="blue_poi" type="building" color="0,0,220" x="1186.89" y="474.68" width="14" height="14" layer="5"/>
    <parkingArea id="yellow" lane="481_0" startPos="48.92" endPos="73.92" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="yellow_poi" type="building" color="230,200,0" x="152.43" y="1328.27" width="14" height="14" layer="5"/>
    <parkingArea id="orange" lane="-107_0" startPos="97.07" endPos="122.07" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="orange_poi" type="building" color="255,140,0" x="951.11" y="356.47" width="14" height="14" layer="5"/>
    <parkingArea id="purple" lane="614_0" startPos="49.86" endPos="74.86" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="purple_poi" type="building" color="140,0,160" x="242.60" y="740.51" width="14" height="14" layer="5"/>
</additional>
