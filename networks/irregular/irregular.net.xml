<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="651.03,521.15" convBoundary="0.00,0.00,1473.41,1597.60" origBoundary="-651.03,-521.15,822.38,1076.45" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="6.77" length="11.27" shape="662.04,531.71 658.52,530.44 655.78,530.34 653.84,531.44 652.69,533.71"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" speed="13.89" length="23.81" shape="662.04,531.71 640.53,521.56"/>
        <lane id=":1_1_1" index="1" speed="13.89" length="23.81" shape="663.42,528.82 641.88,518.66"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="8.81" length="5.13" shape="663.42,528.82 659.13,526.01"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" speed="8.81" length="18.62" shape="659.13,526.01 657.51,524.96 655.24,520.71 656.59,516.09 661.58,511.09"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="5.72" length="9.19" shape="665.46,516.18 663.53,518.12 663.00,519.90 663.89,521.55 666.17,523.04"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="13.89" length="23.33" shape="665.46,516.18 660.47,520.12 657.05,523.59 654.64,527.75 652.69,533.71"/>
        <lane id=":1_5_1" index="1" speed="13.89" length="23.33" shape="663.52,513.64 658.35,517.85 654.53,521.92 651.73,526.66 649.60,532.90"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="12.65" length="5.61" shape="663.52,513.64 658.80,516.67"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" speed="12.65" length="17.73" shape="658.80,516.67 657.56,517.47 651.96,519.58 646.74,519.97 641.88,518.66"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" speed="10.66" length="16.39" shape="644.58,512.85 647.71,513.61 651.27,513.14 655.24,511.45 659.64,508.55"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" speed="13.89" length="23.86" shape="644.58,512.85 666.17,523.04"/>
        <lane id=":1_9_1" index="1" speed="13.89" length="23.86" shape="643.23,515.76 664.80,525.93"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" speed="10.11" length="4.47" shape="643.23,515.76 646.92,518.28"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" speed="10.11" length="15.62" shape="646.92,518.28 647.26,518.52 649.66,522.30 650.44,527.09 649.60,532.90"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" speed="7.64" length="11.08" shape="643.41,531.27 643.96,527.87 643.67,525.11 642.52,523.01 640.53,521.56"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" speed="13.89" length="27.42" shape="643.41,531.27 645.90,524.49 649.49,518.56 654.10,513.30 659.64,508.55"/>
        <lane id=":1_13_1" index="1" speed="13.89" length="27.42" shape="646.50,532.09 648.81,525.58 652.01,520.24 656.22,515.57 661.58,511.09"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" speed="9.43" length="5.87" shape="646.50,532.09 648.95,526.75"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" speed="9.43" length="17.14" shape="648.95,526.75 652.81,523.94 658.09,523.67 664.80,525.93"/>
    </edge>
    <edge id=":106_0" function="internal">
        <lane id=":106_0_0" index="0" speed="13.89" length="27.35" shape="1065.20,395.48 1058.02,396.58 1051.05,396.56 1044.23,395.31 1037.49,392.71"/>
        <lane id=":106_0_1" index="1" speed="13.89" length="27.35" shape="1064.51,392.36 1057.65,393.50 1051.41,393.56 1045.32,392.39 1038.90,389.84"/>
    </edge>
    <edge id=":106_2" function="internal">
        <lane id=":106_2_0" index="0" speed="8.83" length="6.68" shape="1064.51,392.36 1057.85,392.90"/>
    </edge>
    <edge id=":106_8" function="internal">
        <lane id=":106_8_0" index="0" speed="8.83" length="16.45" shape="1057.85,392.90 1057.73,392.91 1053.36,391.01 1051.40,386.67 1051.85,379.88"/>
    </edge>
    <edge id=":106_3" function="internal">
        <lane id=":106_3_0" index="0" speed="5.79" length="9.15" shape="1058.12,381.17 1057.94,383.86 1058.72,385.58 1060.44,386.33 1063.13,386.11"/>
    </edge>
    <edge id=":106_4" function="internal">
        <lane id=":106_4_0" index="0" speed="9.18" length="22.66" shape="1054.98,380.53 1052.77,386.97 1049.35,390.66 1044.73,391.62 1038.90,389.84"/>
    </edge>
    <edge id=":106_5" function="internal">
        <lane id=":106_5_0" index="0" speed="6.39" length="10.33" shape="1041.72,384.09 1044.20,384.79 1046.19,384.21 1047.70,382.36 1048.72,379.23"/>
    </edge>
    <edge id=":106_6" function="internal">
        <lane id=":106_6_0" index="0" speed="13.89" length="23.19" shape="1041.72,384.09 1047.48,386.57 1052.13,387.56 1056.93,387.33 1063.13,386.11"/>
        <lane id=":106_6_1" index="1" speed="13.89" length="23.19" shape="1040.31,386.97 1046.40,389.48 1051.77,390.56 1057.29,390.41 1063.82,389.23"/>
    </edge>
    <edge id=":108_0" function="internal">
        <lane id=":108_0_0" index="0" speed="9.42" length="10.92" shape="904.97,823.24 902.23,822.56 899.90,821.32 897.97,819.52 896.44,817.15"/>
        <lane id=":108_0_1" index="1" speed="8.04" length="7.80" shape="905.39,820.06 903.44,819.58 901.77,818.70 900.39,817.41 899.30,815.72"/>
    </edge>
    <edge id=":108_2" function="internal">
        <lane id=":108_2_0" index="0" speed="4.06" length="1.56" shape="905.02,812.85 905.24,813.19 905.52,813.45 905.85,813.63 906.24,813.72"/>
        <lane id=":108_2_1" index="1" speed="6.37" length="4.68" shape="902.16,814.29 902.82,815.30 903.65,816.07 904.65,816.60 905.82,816.89"/>
    </edge>
    <edge id=":11_0" function="internal">
        <lane id=":11_0_0" index="0" speed="5.72" length="9.20" shape="846.29,717.08 844.74,714.82 843.09,713.97 841.31,714.54 839.42,716.52"/>
    </edge>
    <edge id=":11_1" function="internal">
        <lane id=":11_1_0" index="0" speed="13.89" length="22.20" shape="846.29,717.08 843.41,711.43 841.24,707.00 839.42,702.43 837.56,696.39"/>
        <lane id=":11_1_1" index="1" speed="13.89" length="22.20" shape="849.15,715.65 846.30,710.09 844.21,705.86 842.47,701.49 840.65,695.54"/>
    </edge>
    <edge id=":11_3" function="internal">
        <lane id=":11_3_0" index="0" speed="13.89" length="20.95" shape="846.82,693.84 848.57,699.61 850.16,703.57 852.10,707.40 854.87,712.78"/>
        <lane id=":11_3_1" index="1" speed="13.89" length="20.95" shape="843.73,694.69 845.52,700.55 847.19,704.71 849.20,708.75 852.01,714.21"/>
    </edge>
    <edge id=":11_5" function="internal">
        <lane id=":11_5_0" index="0" speed="13.88" length="3.43" shape="843.73,694.69 844.03,698.11"/>
    </edge>
    <edge id=":11_9" function="internal">
        <lane id=":11_9_0" index="0" speed="13.88" length="18.29" shape="844.03,698.11 844.08,698.78 843.05,703.46 840.63,708.75 836.83,714.64"/>
    </edge>
    <edge id=":11_6" function="internal">
        <lane id=":11_6_0" index="0" speed="11.97" length="16.03" shape="831.65,710.88 834.71,706.26 836.72,702.31 837.67,699.02 837.56,696.39"/>
        <lane id=":11_6_1" index="1" speed="12.96" length="18.87" shape="834.24,712.76 837.67,707.51 839.88,702.89 840.88,698.90 840.65,695.54"/>
    </edge>
    <edge id=":11_8" function="internal">
        <lane id=":11_8_0" index="0" speed="8.81" length="23.79" shape="834.24,712.76 839.13,707.64 843.72,706.18 848.02,708.37 852.01,714.21"/>
    </edge>
    <edge id=":128_0" function="internal">
        <lane id=":128_0_0" index="0" speed="3.65" length="4.67" shape="712.42,886.04 711.07,886.54 710.19,886.39 709.78,885.60 709.84,884.16"/>
    </edge>
    <edge id=":131_0" function="internal">
        <lane id=":131_0_0" index="0" speed="9.30" length="18.84" shape="1330.57,608.26 1327.05,605.31 1323.09,604.30 1318.68,605.24 1313.83,608.12"/>
    </edge>
    <edge id=":131_1" function="internal">
        <lane id=":131_1_0" index="0" speed="13.89" length="28.12" shape="1330.57,608.26 1325.50,603.18 1319.88,599.30 1313.65,596.40 1306.73,594.27"/>
    </edge>
    <edge id=":131_2" function="internal">
        <lane id=":131_2_0" index="0" speed="13.89" length="31.17" shape="1330.57,608.26 1325.92,602.03 1321.74,595.08 1318.17,587.79 1315.42,580.52"/>
        <lane id=":131_2_1" index="1" speed="13.89" length="31.17" shape="1333.02,606.21 1328.47,600.15 1324.49,593.57 1321.13,586.64 1318.47,579.54"/>
    </edge>
    <edge id=":131_4" function="internal">
        <lane id=":131_4_0" index="0" speed="8.81" length="7.21" shape="1333.02,606.21 1329.17,600.11"/>
    </edge>
    <edge id=":131_25" function="internal">
        <lane id=":131_25_0" index="0" speed="8.81" length="16.90" shape="1329.17,600.11 1328.89,595.28 1332.16,591.70 1338.99,589.40"/>
    </edge>
    <edge id=":131_5" function="internal">
        <lane id=":131_5_0" index="0" speed="5.69" length="9.22" shape="1340.21,595.68 1337.60,596.56 1336.35,597.93 1336.46,599.77 1337.93,602.11"/>
    </edge>
    <edge id=":131_6" function="internal">
        <lane id=":131_6_0" index="0" speed="13.89" length="29.42" shape="1340.21,595.68 1333.07,597.58 1326.32,600.35 1319.93,603.89 1313.83,608.12"/>
    </edge>
    <edge id=":131_7" function="internal">
        <lane id=":131_7_0" index="0" speed="13.89" length="33.02" shape="1340.21,595.68 1332.21,596.60 1323.43,596.60 1314.68,595.78 1306.73,594.27"/>
        <lane id=":131_7_1" index="1" speed="13.89" length="33.02" shape="1339.60,592.54 1331.81,593.47 1323.51,593.47 1315.24,592.67 1307.51,591.17"/>
    </edge>
    <edge id=":131_9" function="internal">
        <lane id=":131_9_0" index="0" speed="11.49" length="7.51" shape="1339.60,592.54 1332.30,592.89 1332.11,592.83"/>
    </edge>
    <edge id=":131_26" function="internal">
        <lane id=":131_26_0" index="0" speed="11.49" length="20.10" shape="1332.11,592.83 1326.34,590.84 1321.73,586.39 1318.47,579.54"/>
    </edge>
    <edge id=":131_10" function="internal">
        <lane id=":131_10_0" index="0" speed="9.40" length="18.16" shape="1324.56,577.58 1326.71,582.13 1329.73,585.10 1333.62,586.47 1338.38,586.25"/>
    </edge>
    <edge id=":131_11" function="internal">
        <lane id=":131_11_0" index="0" speed="13.89" length="28.73" shape="1324.56,577.58 1327.04,584.35 1329.99,590.54 1333.57,596.38 1337.93,602.11"/>
        <lane id=":131_11_1" index="1" speed="13.89" length="28.73" shape="1321.51,578.56 1324.08,585.50 1327.24,592.05 1331.02,598.26 1335.48,604.16"/>
    </edge>
    <edge id=":131_13" function="internal">
        <lane id=":131_13_0" index="0" speed="13.38" length="3.79" shape="1321.51,578.56 1322.15,582.30"/>
    </edge>
    <edge id=":131_14" function="internal">
        <lane id=":131_14_0" index="0" speed="8.70" length="2.75" shape="1321.51,578.56 1321.76,581.30"/>
    </edge>
    <edge id=":131_27" function="internal">
        <lane id=":131_27_0" index="0" speed="13.38" length="26.99" shape="1322.15,582.30 1322.82,586.18 1321.65,593.23 1318.01,599.69 1311.89,605.58"/>
    </edge>
    <edge id=":131_28" function="internal">
        <lane id=":131_28_0" index="0" speed="8.70" length="21.41" shape="1321.76,581.30 1322.10,585.09 1319.52,589.55 1314.43,591.66 1307.51,591.17"/>
    </edge>
    <edge id=":131_15" function="internal">
        <lane id=":131_15_0" index="0" speed="5.97" length="10.59" shape="1309.05,584.95 1312.63,585.47 1314.88,584.90 1315.81,583.25 1315.42,580.52"/>
    </edge>
    <edge id=":131_16" function="internal">
        <lane id=":131_16_0" index="0" speed="13.89" length="30.27" shape="1309.05,584.95 1316.35,586.44 1323.67,587.23 1331.02,587.20 1338.38,586.25"/>
        <lane id=":131_16_1" index="1" speed="13.89" length="30.27" shape="1308.28,588.06 1315.79,589.56 1323.59,590.35 1331.42,590.33 1338.99,589.40"/>
    </edge>
    <edge id=":131_18" function="internal">
        <lane id=":131_18_0" index="0" speed="13.89" length="5.56" shape="1308.28,588.06 1313.56,589.80"/>
    </edge>
    <edge id=":131_19" function="internal">
        <lane id=":131_19_0" index="0" speed="8.30" length="2.68" shape="1308.28,588.06 1310.67,589.27"/>
    </edge>
    <edge id=":131_29" function="internal">
        <lane id=":131_29_0" index="0" speed="13.89" length="26.49" shape="1313.56,589.80 1315.72,590.51 1323.11,594.14 1329.89,598.75 1335.48,604.16"/>
    </edge>
    <edge id=":131_30" function="internal">
        <lane id=":131_30_0" index="0" speed="8.30" length="20.63" shape="1310.67,589.27 1314.02,590.96 1316.67,595.46 1316.02,600.64 1311.89,605.58"/>
    </edge>
    <edge id=":131_20" function="internal">
        <lane id=":131_20_0" index="0" speed="5.53" length="9.47" shape="1308.02,600.48 1310.12,598.43 1310.61,596.71 1309.48,595.32 1306.73,594.27"/>
    </edge>
    <edge id=":131_21" function="internal">
        <lane id=":131_21_0" index="0" speed="11.58" length="22.85" shape="1308.02,600.48 1312.64,596.07 1315.42,591.27 1316.34,586.08 1315.42,580.52"/>
    </edge>
    <edge id=":131_22" function="internal">
        <lane id=":131_22_0" index="0" speed="13.89" length="33.04" shape="1308.02,600.48 1314.74,595.98 1322.50,591.81 1330.61,588.43 1338.38,586.25"/>
        <lane id=":131_22_1" index="1" speed="13.89" length="33.04" shape="1309.95,603.03 1316.47,598.61 1323.78,594.66 1331.43,591.48 1338.99,589.40"/>
    </edge>
    <edge id=":131_24" function="internal">
        <lane id=":131_24_0" index="0" speed="11.40" length="28.81" shape="1309.95,603.03 1317.18,598.82 1323.85,597.60 1329.94,599.38 1335.48,604.16"/>
    </edge>
    <edge id=":135_0" function="internal">
        <lane id=":135_0_0" index="0" speed="5.97" length="10.48" shape="236.61,1036.26 234.38,1034.66 232.48,1034.70 230.91,1036.37 229.67,1039.69"/>
    </edge>
    <edge id=":135_1" function="internal">
        <lane id=":135_1_0" index="0" speed="11.80" length="22.75" shape="236.61,1036.26 232.13,1032.87 227.12,1031.20 221.59,1031.27 215.53,1033.08"/>
    </edge>
    <edge id=":135_2" function="internal">
        <lane id=":135_2_0" index="0" speed="13.89" length="29.11" shape="236.61,1036.26 215.64,1016.21"/>
        <lane id=":135_2_1" index="1" speed="13.89" length="29.11" shape="238.89,1034.01 217.78,1013.83"/>
    </edge>
    <edge id=":135_4" function="internal">
        <lane id=":135_4_0" index="0" speed="10.43" length="5.53" shape="238.89,1034.01 235.41,1029.71"/>
    </edge>
    <edge id=":135_25" function="internal">
        <lane id=":135_25_0" index="0" speed="10.43" length="18.11" shape="235.41,1029.71 234.23,1028.25 232.04,1022.86 232.31,1017.84 235.05,1013.20"/>
    </edge>
    <edge id=":135_5" function="internal">
        <lane id=":135_5_0" index="0" speed="8.10" length="13.87" shape="239.83,1017.46 238.57,1019.87 238.76,1022.68 240.38,1025.90 243.44,1029.51"/>
    </edge>
    <edge id=":135_6" function="internal">
        <lane id=":135_6_0" index="0" speed="13.89" length="24.74" shape="239.83,1017.46 235.79,1022.72 233.20,1027.74 231.39,1033.18 229.67,1039.69"/>
    </edge>
    <edge id=":135_7" function="internal">
        <lane id=":135_7_0" index="0" speed="13.89" length="28.42" shape="239.83,1017.46 234.52,1022.50 228.64,1026.61 222.28,1030.05 215.53,1033.08"/>
        <lane id=":135_7_1" index="1" speed="13.89" length="28.42" shape="237.44,1015.33 232.31,1020.24 226.82,1024.07 220.86,1027.23 214.29,1030.13"/>
    </edge>
    <edge id=":135_9" function="internal">
        <lane id=":135_9_0" index="0" speed="9.91" length="5.35" shape="237.44,1015.33 233.20,1018.61"/>
    </edge>
    <edge id=":135_26" function="internal">
        <lane id=":135_26_0" index="0" speed="9.91" length="17.04" shape="233.20,1018.61 228.52,1019.45 223.38,1017.85 217.78,1013.83"/>
    </edge>
    <edge id=":135_10" function="internal">
        <lane id=":135_10_0" index="0" speed="7.42" length="12.10" shape="222.07,1009.07 225.30,1011.52 228.15,1012.66 230.60,1012.52 232.66,1011.07"/>
    </edge>
    <edge id=":135_11" function="internal">
        <lane id=":135_11_0" index="0" speed="13.89" length="29.48" shape="222.07,1009.07 243.44,1029.51"/>
        <lane id=":135_11_1" index="1" speed="13.89" length="29.48" shape="219.92,1011.45 241.16,1031.76"/>
    </edge>
    <edge id=":135_13" function="internal">
        <lane id=":135_13_0" index="0" speed="13.89" length="6.43" shape="219.92,1011.45 224.06,1016.38"/>
    </edge>
    <edge id=":135_14" function="internal">
        <lane id=":135_14_0" index="0" speed="9.19" length="5.35" shape="219.92,1011.45 223.27,1015.62"/>
    </edge>
    <edge id=":135_27" function="internal">
        <lane id=":135_27_0" index="0" speed="13.89" length="23.33" shape="224.06,1016.38 224.53,1016.94 227.17,1023.34 227.85,1030.65 226.58,1038.88"/>
    </edge>
    <edge id=":135_28" function="internal">
        <lane id=":135_28_0" index="0" speed="9.19" length="20.08" shape="223.27,1015.62 224.19,1016.78 224.67,1021.67 221.37,1026.12 214.29,1030.13"/>
    </edge>
    <edge id=":135_15" function="internal">
        <lane id=":135_15_0" index="0" speed="6.33" length="11.35" shape="211.80,1024.24 215.29,1022.36 217.10,1020.39 217.22,1018.34 215.64,1016.21"/>
    </edge>
    <edge id=":135_16" function="internal">
        <lane id=":135_16_0" index="0" speed="13.89" length="25.63" shape="211.80,1024.24 218.01,1021.59 223.19,1018.99 227.89,1015.73 232.66,1011.07"/>
        <lane id=":135_16_1" index="1" speed="13.89" length="25.63" shape="213.04,1027.18 219.43,1024.41 225.00,1021.53 230.10,1017.99 235.05,1013.20"/>
    </edge>
    <edge id=":135_18" function="internal">
        <lane id=":135_18_0" index="0" speed="13.58" length="5.43" shape="213.04,1027.18 218.25,1025.65"/>
    </edge>
    <edge id=":135_19" function="internal">
        <lane id=":135_19_0" index="0" speed="8.34" length="3.10" shape="213.04,1027.18 216.09,1026.63"/>
    </edge>
    <edge id=":135_29" function="internal">
        <lane id=":135_29_0" index="0" speed="13.58" length="24.99" shape="218.25,1025.65 221.04,1024.83 228.39,1024.81 235.10,1027.12 241.16,1031.76"/>
    </edge>
    <edge id=":135_30" function="internal">
        <lane id=":135_30_0" index="0" speed="8.34" length="20.14" shape="216.09,1026.63 219.37,1026.03 224.18,1027.97 226.80,1032.45 226.58,1038.88"/>
    </edge>
    <edge id=":135_20" function="internal">
        <lane id=":135_20_0" index="0" speed="5.55" length="9.42" shape="220.38,1037.27 220.76,1034.38 220.08,1032.72 218.34,1032.28 215.53,1033.08"/>
    </edge>
    <edge id=":135_21" function="internal">
        <lane id=":135_21_0" index="0" speed="12.46" length="22.75" shape="220.38,1037.27 221.41,1030.85 220.97,1025.20 219.04,1020.32 215.64,1016.21"/>
    </edge>
    <edge id=":135_22" function="internal">
        <lane id=":135_22_0" index="0" speed="13.89" length="28.46" shape="220.38,1037.27 222.43,1030.14 224.97,1023.34 228.29,1016.95 232.66,1011.07"/>
        <lane id=":135_22_1" index="1" speed="13.89" length="28.46" shape="223.48,1038.07 225.41,1031.15 227.71,1024.81 230.79,1018.87 235.05,1013.20"/>
    </edge>
    <edge id=":135_24" function="internal">
        <lane id=":135_24_0" index="0" speed="9.00" length="25.73" shape="223.48,1038.07 226.45,1030.50 230.39,1026.92 235.29,1027.34 241.16,1031.76"/>
    </edge>
    <edge id=":139_0" function="internal">
        <lane id=":139_0_0" index="0" speed="13.89" length="20.17" shape="565.45,1275.52 559.03,1256.54"/>
        <lane id=":139_0_1" index="1" speed="13.89" length="20.17" shape="568.53,1274.64 562.02,1255.40"/>
    </edge>
    <edge id=":139_2" function="internal">
        <lane id=":139_2_0" index="0" speed="10.21" length="3.45" shape="568.53,1274.64 568.12,1271.21"/>
    </edge>
    <edge id=":139_9" function="internal">
        <lane id=":139_9_0" index="0" speed="10.21" length="16.24" shape="568.12,1271.21 567.97,1269.89 569.15,1265.63 572.08,1261.86 576.74,1258.56"/>
    </edge>
    <edge id=":139_3" function="internal">
        <lane id=":139_3_0" index="0" speed="7.76" length="10.99" shape="579.83,1264.17 577.03,1266.08 575.24,1268.17 574.46,1270.43 574.68,1272.88"/>
        <lane id=":139_3_1" index="1" speed="9.07" length="15.34" shape="578.28,1261.37 574.55,1263.97 572.20,1266.90 571.21,1270.16 571.60,1273.76"/>
    </edge>
    <edge id=":139_5" function="internal">
        <lane id=":139_5_0" index="0" speed="9.06" length="20.45" shape="578.28,1261.37 572.93,1263.38 568.44,1263.06 564.80,1260.40 562.02,1255.40"/>
    </edge>
    <edge id=":139_6" function="internal">
        <lane id=":139_6_0" index="0" speed="6.22" length="9.05" shape="568.00,1253.12 569.23,1255.33 570.84,1256.51 572.83,1256.65 575.19,1255.76"/>
    </edge>
    <edge id=":139_7" function="internal">
        <lane id=":139_7_0" index="0" speed="13.89" length="20.72" shape="568.00,1253.12 574.68,1272.88"/>
        <lane id=":139_7_1" index="1" speed="13.89" length="20.72" shape="565.01,1254.26 571.60,1273.76"/>
    </edge>
    <edge id=":15_0" function="internal">
        <lane id=":15_0_0" index="0" speed="11.75" length="19.82" shape="1017.77,657.61 1015.31,650.70 1012.85,645.63 1010.40,642.41 1007.97,641.03"/>
        <lane id=":15_0_1" index="1" speed="12.68" length="23.20" shape="1020.83,656.65 1017.99,648.92 1015.00,643.21 1011.86,639.54 1008.56,637.88"/>
    </edge>
    <edge id=":15_2" function="internal">
        <lane id=":15_2_0" index="0" speed="8.15" length="23.55" shape="1020.83,656.65 1020.46,650.22 1023.21,645.65 1028.18,643.69 1034.46,645.12"/>
    </edge>
    <edge id=":15_3" function="internal">
        <lane id=":15_3_0" index="0" speed="5.48" length="9.72" shape="1031.54,650.82 1028.64,649.73 1026.91,650.02 1026.34,651.68 1026.93,654.72"/>
    </edge>
    <edge id=":15_4" function="internal">
        <lane id=":15_4_0" index="0" speed="13.89" length="26.10" shape="1031.54,650.82 1025.48,647.63 1020.10,644.92 1014.54,642.70 1007.97,641.03"/>
        <lane id=":15_4_1" index="1" speed="13.89" length="26.10" shape="1033.00,647.97 1026.81,644.74 1021.13,641.92 1015.27,639.61 1008.56,637.88"/>
    </edge>
    <edge id=":15_6" function="internal">
        <lane id=":15_6_0" index="0" speed="13.89" length="27.90" shape="1009.76,631.59 1016.74,633.41 1023.18,635.93 1029.45,638.95 1035.91,642.27"/>
        <lane id=":15_6_1" index="1" speed="13.89" length="27.90" shape="1009.16,634.74 1016.00,636.51 1022.15,638.92 1028.13,641.84 1034.46,645.12"/>
    </edge>
    <edge id=":15_8" function="internal">
        <lane id=":15_8_0" index="0" speed="13.56" length="3.91" shape="1009.16,634.74 1012.71,636.38"/>
    </edge>
    <edge id=":15_9" function="internal">
        <lane id=":15_9_0" index="0" speed="13.56" length="22.69" shape="1012.71,636.38 1013.32,636.66 1017.15,640.79 1020.67,647.14 1023.88,655.69"/>
    </edge>
    <edge id=":17_0" function="internal">
        <lane id=":17_0_0" index="0" speed="9.39" length="17.32" shape="445.85,802.17 440.16,799.19 435.60,797.64 432.17,797.53 429.87,798.85"/>
    </edge>
    <edge id=":17_1" function="internal">
        <lane id=":17_1_0" index="0" speed="13.89" length="33.83" shape="445.85,802.17 437.81,796.40 432.17,790.01 428.93,783.00 428.08,775.36"/>
        <lane id=":17_1_1" index="1" speed="13.89" length="30.37" shape="447.48,799.41 440.16,794.19 435.02,788.47 432.06,782.24 431.27,775.50"/>
    </edge>
    <edge id=":17_3" function="internal">
        <lane id=":17_3_0" index="0" speed="8.21" length="23.48" shape="447.48,799.41 442.87,794.92 441.77,789.73 444.07,784.95 449.61,781.67"/>
    </edge>
    <edge id=":17_4" function="internal">
        <lane id=":17_4_0" index="0" speed="5.49" length="9.62" shape="451.46,787.80 448.68,789.01 447.62,790.43 448.31,792.06 450.73,793.90"/>
    </edge>
    <edge id=":17_5" function="internal">
        <lane id=":17_5_0" index="0" speed="13.89" length="25.60" shape="451.46,787.80 444.96,789.68 439.51,791.56 434.63,794.32 429.87,798.85"/>
        <lane id=":17_5_1" index="1" speed="13.89" length="25.60" shape="450.54,784.74 443.80,786.77 437.83,788.99 432.43,792.09 427.44,796.78"/>
    </edge>
    <edge id=":17_7" function="internal">
        <lane id=":17_7_0" index="0" speed="9.65" length="7.41" shape="450.54,784.74 443.29,786.28"/>
    </edge>
    <edge id=":17_16" function="internal">
        <lane id=":17_16_0" index="0" speed="9.65" length="19.17" shape="443.29,786.28 442.66,786.41 436.45,785.85 432.47,782.43 431.27,775.50"/>
    </edge>
    <edge id=":17_8" function="internal">
        <lane id=":17_8_0" index="0" speed="7.04" length="13.53" shape="437.67,775.78 438.25,778.30 440.28,779.61 443.76,779.72 448.68,778.61"/>
    </edge>
    <edge id=":17_9" function="internal">
        <lane id=":17_9_0" index="0" speed="13.15" length="25.09" shape="437.67,775.78 438.16,782.25 440.22,787.88 443.87,792.69 449.10,796.66"/>
    </edge>
    <edge id=":17_10" function="internal">
        <lane id=":17_10_0" index="0" speed="13.89" length="23.91" shape="437.67,775.78 437.18,782.53 436.04,788.20 433.76,793.44 429.87,798.85"/>
        <lane id=":17_10_1" index="1" speed="13.89" length="23.91" shape="434.47,775.64 434.10,782.08 433.22,787.10 431.21,791.67 427.44,796.78"/>
    </edge>
    <edge id=":17_12" function="internal">
        <lane id=":17_12_0" index="0" speed="13.89" length="18.73" shape="422.56,792.63 425.85,788.29 427.37,784.80 427.87,780.91 428.08,775.36"/>
    </edge>
    <edge id=":17_13" function="internal">
        <lane id=":17_13_0" index="0" speed="13.89" length="29.15" shape="422.56,792.63 428.03,787.63 434.46,783.85 441.47,780.95 448.68,778.61"/>
        <lane id=":17_13_1" index="1" speed="13.89" length="29.15" shape="425.00,794.70 430.23,789.86 436.14,786.42 442.64,783.86 449.61,781.67"/>
    </edge>
    <edge id=":17_15" function="internal">
        <lane id=":17_15_0" index="0" speed="11.45" length="4.91" shape="425.00,794.70 429.00,791.84"/>
    </edge>
    <edge id=":17_17" function="internal">
        <lane id=":17_17_0" index="0" speed="11.45" length="21.29" shape="429.00,791.84 429.11,791.76 434.50,791.10 441.17,792.74 449.10,796.66"/>
    </edge>
    <edge id=":19_0" function="internal">
        <lane id=":19_0_0" index="0" speed="13.89" length="23.56" shape="577.09,857.81 575.88,864.26 574.64,869.54 572.98,874.69 570.49,880.74"/>
        <lane id=":19_0_1" index="1" speed="13.89" length="23.56" shape="573.94,857.24 572.76,863.58 571.60,868.61 570.02,873.51 567.56,879.45"/>
    </edge>
    <edge id=":19_2" function="internal">
        <lane id=":19_2_0" index="0" speed="8.86" length="5.18" shape="573.94,857.24 572.32,862.16"/>
    </edge>
    <edge id=":19_8" function="internal">
        <lane id=":19_8_0" index="0" speed="8.86" length="17.23" shape="572.32,862.16 571.90,863.42 568.54,866.71 563.85,867.10 557.85,864.61"/>
    </edge>
    <edge id=":19_3" function="internal">
        <lane id=":19_3_0" index="0" speed="5.88" length="9.11" shape="561.10,859.10 563.54,860.11 565.45,859.95 566.82,858.61 567.65,856.10"/>
    </edge>
    <edge id=":19_4" function="internal">
        <lane id=":19_4_0" index="0" speed="10.17" length="21.47" shape="559.47,861.85 564.70,865.74 567.79,869.97 568.74,874.54 567.56,879.45"/>
    </edge>
    <edge id=":19_5" function="internal">
        <lane id=":19_5_0" index="0" speed="7.75" length="12.05" shape="561.71,876.86 562.19,874.41 561.43,872.01 559.44,869.66 556.22,867.36"/>
    </edge>
    <edge id=":19_6" function="internal">
        <lane id=":19_6_0" index="0" speed="13.89" length="22.05" shape="561.71,876.86 564.09,871.14 565.53,866.74 566.54,862.21 567.65,856.10"/>
        <lane id=":19_6_1" index="1" speed="13.89" length="22.05" shape="564.64,878.16 567.05,872.32 568.56,867.67 569.65,862.89 570.79,856.67"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="13.89" length="24.82" shape="815.07,614.69 812.86,609.21 809.42,604.42 804.77,600.30 798.90,596.88"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" speed="13.89" length="31.07" shape="815.07,614.69 808.17,584.26"/>
        <lane id=":2_1_1" index="1" speed="13.89" length="31.07" shape="818.16,613.84 811.31,583.67"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" speed="8.82" length="6.97" shape="818.16,613.84 817.23,606.94"/>
    </edge>
    <edge id=":2_16" function="internal">
        <lane id=":2_16_0" index="0" speed="8.82" length="16.56" shape="817.23,606.94 818.94,602.45 823.27,600.39 830.23,600.75"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" speed="5.74" length="9.18" shape="829.04,607.04 826.32,606.90 824.63,607.70 823.97,609.45 824.33,612.15"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" speed="13.89" length="31.47" shape="829.04,607.04 821.45,605.27 813.67,602.87 806.03,600.01 798.90,596.88"/>
        <lane id=":2_5_1" index="1" speed="13.89" length="31.47" shape="829.63,603.90 822.17,602.16 814.65,599.85 807.29,597.09 800.27,593.99"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" speed="13.25" length="6.73" shape="829.63,603.90 823.27,601.71"/>
    </edge>
    <edge id=":2_17" function="internal">
        <lane id=":2_17_0" index="0" speed="13.25" length="22.43" shape="823.27,601.71 822.83,601.56 817.50,597.41 813.67,591.44 811.31,583.67"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" speed="11.41" length="21.44" shape="817.60,582.50 819.34,588.34 822.12,592.81 825.95,595.89 830.83,597.61"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" speed="13.89" length="30.53" shape="817.60,582.50 824.33,612.15"/>
        <lane id=":2_9_1" index="1" speed="13.89" length="30.53" shape="814.46,583.09 821.24,612.99"/>
    </edge>
    <edge id=":2_11" function="internal">
        <lane id=":2_11_0" index="0" speed="8.82" length="4.33" shape="814.46,583.09 814.71,587.41"/>
    </edge>
    <edge id=":2_18" function="internal">
        <lane id=":2_18_0" index="0" speed="8.82" length="21.55" shape="814.71,587.41 814.92,591.03 812.71,595.50 807.83,596.48 800.27,593.99"/>
    </edge>
    <edge id=":2_12" function="internal">
        <lane id=":2_12_0" index="0" speed="5.57" length="9.38" shape="803.02,588.21 805.76,589.11 807.53,588.75 808.33,587.14 808.17,584.26"/>
    </edge>
    <edge id=":2_13" function="internal">
        <lane id=":2_13_0" index="0" speed="13.89" length="29.84" shape="803.02,588.21 809.80,591.23 816.63,593.82 823.61,595.96 830.83,597.61"/>
        <lane id=":2_13_1" index="1" speed="13.89" length="29.84" shape="801.65,591.10 808.54,594.16 815.64,596.84 822.89,599.06 830.23,600.75"/>
    </edge>
    <edge id=":2_15" function="internal">
        <lane id=":2_15_0" index="0" speed="13.89" length="6.15" shape="801.65,591.10 806.95,594.21"/>
    </edge>
    <edge id=":2_19" function="internal">
        <lane id=":2_19_0" index="0" speed="13.89" length="24.16" shape="806.95,594.21 808.73,595.25 814.35,600.29 818.52,606.20 821.24,612.99"/>
    </edge>
    <edge id=":21_0" function="internal">
        <lane id=":21_0_0" index="0" speed="8.80" length="26.20" shape="303.02,460.14 295.88,458.88 291.57,454.91 290.57,449.14 293.37,442.46"/>
        <lane id=":21_0_1" index="1" speed="7.98" length="21.29" shape="302.87,456.94 296.29,456.44 292.94,454.16 292.84,450.12 295.98,444.31"/>
    </edge>
    <edge id=":21_2" function="internal">
        <lane id=":21_2_0" index="0" speed="4.03" length="4.26" shape="301.20,448.02 300.57,449.18 300.59,449.99 301.26,450.45 302.57,450.55"/>
        <lane id=":21_2_1" index="1" speed="6.32" length="12.77" shape="298.59,446.17 296.71,449.65 296.77,452.08 298.77,453.44 302.72,453.74"/>
    </edge>
    <edge id=":213_0" function="internal">
        <lane id=":213_0_0" index="0" speed="6.03" length="9.07" shape="705.61,181.77 703.25,180.71 701.30,180.79 699.76,181.99 698.64,184.32"/>
    </edge>
    <edge id=":213_1" function="internal">
        <lane id=":213_1_0" index="0" speed="13.89" length="25.04" shape="705.61,181.77 699.87,178.48 694.75,176.32 689.36,174.89 682.82,173.77"/>
        <lane id=":213_1_1" index="1" speed="13.89" length="25.04" shape="707.32,179.06 701.38,175.70 695.84,173.39 690.03,171.80 683.30,170.60"/>
    </edge>
    <edge id=":213_3" function="internal">
        <lane id=":213_3_0" index="0" speed="13.89" length="5.17" shape="707.32,179.06 703.19,175.94"/>
    </edge>
    <edge id=":213_16" function="internal">
        <lane id=":213_16_0" index="0" speed="13.89" length="21.63" shape="703.19,175.94 701.75,174.85 697.53,170.08 694.31,164.53 691.74,157.98"/>
    </edge>
    <edge id=":213_4" function="internal">
        <lane id=":213_4_0" index="0" speed="13.89" length="22.55" shape="697.82,155.97 699.97,161.99 702.28,166.37 705.58,169.97 710.73,173.65"/>
    </edge>
    <edge id=":213_5" function="internal">
        <lane id=":213_5_0" index="0" speed="13.89" length="27.84" shape="697.82,155.97 699.70,163.07 700.54,170.13 700.23,177.20 698.64,184.32"/>
        <lane id=":213_5_1" index="1" speed="13.89" length="27.84" shape="694.78,156.98 696.66,163.76 697.50,170.15 697.18,176.54 695.59,183.35"/>
    </edge>
    <edge id=":213_7" function="internal">
        <lane id=":213_7_0" index="0" speed="8.81" length="6.86" shape="694.78,156.98 696.03,163.73"/>
    </edge>
    <edge id=":213_17" function="internal">
        <lane id=":213_17_0" index="0" speed="8.81" length="16.81" shape="696.03,163.73 696.06,163.89 694.58,168.46 690.32,170.70 683.30,170.60"/>
    </edge>
    <edge id=":213_8" function="internal">
        <lane id=":213_8_0" index="0" speed="5.73" length="9.19" shape="684.25,164.27 686.97,164.31 688.63,163.44 689.20,161.67 688.71,158.98"/>
    </edge>
    <edge id=":213_9" function="internal">
        <lane id=":213_9_0" index="0" speed="13.89" length="27.65" shape="684.25,164.27 691.37,165.61 698.02,167.52 704.41,170.14 710.73,173.65"/>
        <lane id=":213_9_1" index="1" speed="13.89" length="27.65" shape="683.77,167.44 690.70,168.71 696.93,170.45 702.90,172.92 709.02,176.35"/>
    </edge>
    <edge id=":213_11" function="internal">
        <lane id=":213_11_0" index="0" speed="9.61" length="6.94" shape="683.77,167.44 690.45,169.31"/>
    </edge>
    <edge id=":213_18" function="internal">
        <lane id=":213_18_0" index="0" speed="9.61" length="16.53" shape="690.45,169.31 690.55,169.34 694.78,172.62 696.46,177.29 695.59,183.35"/>
    </edge>
    <edge id=":213_12" function="internal">
        <lane id=":213_12_0" index="0" speed="7.01" length="11.94" shape="689.49,181.41 689.83,178.55 688.83,176.33 686.49,174.73 682.82,173.77"/>
    </edge>
    <edge id=":213_13" function="internal">
        <lane id=":213_13_0" index="0" speed="13.89" length="23.95" shape="689.49,181.41 691.08,175.22 691.41,170.18 690.58,165.15 688.71,158.98"/>
        <lane id=":213_13_1" index="1" speed="13.89" length="23.95" shape="692.54,182.38 694.13,175.88 694.45,170.17 693.62,164.46 691.74,157.98"/>
    </edge>
    <edge id=":213_15" function="internal">
        <lane id=":213_15_0" index="0" speed="8.94" length="3.26" shape="692.54,182.38 693.95,179.44"/>
    </edge>
    <edge id=":213_19" function="internal">
        <lane id=":213_19_0" index="0" speed="8.94" length="18.19" shape="693.95,179.44 695.20,176.87 698.83,174.03 703.44,173.86 709.02,176.35"/>
    </edge>
    <edge id=":215_0" function="internal">
        <lane id=":215_0_0" index="0" speed="3.65" length="4.67" shape="365.01,284.61 363.61,284.96 362.75,284.71 362.43,283.88 362.65,282.45"/>
    </edge>
    <edge id=":222_0" function="internal">
        <lane id=":222_0_0" index="0" speed="6.03" length="9.07" shape="456.93,43.77 455.78,41.46 454.22,40.28 452.27,40.23 449.92,41.31"/>
    </edge>
    <edge id=":222_1" function="internal">
        <lane id=":222_1_0" index="0" speed="9.16" length="21.19" shape="459.97,42.76 458.84,36.76 459.91,32.15 463.19,28.95 468.68,27.15"/>
    </edge>
    <edge id=":222_2" function="internal">
        <lane id=":222_2_0" index="0" speed="6.37" length="9.66" shape="469.73,33.47 467.33,34.28 465.91,35.77 465.48,37.92 466.04,40.74"/>
    </edge>
    <edge id=":222_3" function="internal">
        <lane id=":222_3_0" index="0" speed="13.89" length="22.20" shape="469.73,33.47 463.66,34.62 459.28,35.97 455.17,38.03 449.92,41.31"/>
        <lane id=":222_3_1" index="1" speed="13.89" length="22.20" shape="469.21,30.31 462.94,31.54 458.14,33.05 453.62,35.27 448.18,38.63"/>
    </edge>
    <edge id=":222_5" function="internal">
        <lane id=":222_5_0" index="0" speed="13.89" length="24.78" shape="444.71,33.25 450.53,29.75 455.88,27.20 461.51,25.37 468.15,24.00"/>
        <lane id=":222_5_1" index="1" speed="13.89" length="24.78" shape="446.45,35.94 452.07,32.51 457.01,30.13 462.22,28.46 468.68,27.15"/>
    </edge>
    <edge id=":222_7" function="internal">
        <lane id=":222_7_0" index="0" speed="8.94" length="5.82" shape="446.45,35.94 451.74,33.50"/>
    </edge>
    <edge id=":222_8" function="internal">
        <lane id=":222_8_0" index="0" speed="8.94" length="15.61" shape="451.74,33.50 451.99,33.38 456.60,33.50 460.27,36.29 463.00,41.75"/>
    </edge>
    <edge id=":238_0" function="internal">
        <lane id=":238_0_0" index="0" speed="7.60" length="12.10" shape="230.69,281.26 229.76,277.36 228.32,274.63 226.36,273.09 223.88,272.73"/>
    </edge>
    <edge id=":238_1" function="internal">
        <lane id=":238_1_0" index="0" speed="13.89" length="27.96" shape="230.69,281.26 230.26,273.91 231.16,266.77 233.41,259.93 236.99,253.51"/>
        <lane id=":238_1_1" index="1" speed="13.89" length="27.96" shape="233.85,280.79 233.34,273.80 234.06,267.44 236.13,261.39 239.63,255.33"/>
    </edge>
    <edge id=":238_3" function="internal">
        <lane id=":238_3_0" index="0" speed="8.84" length="6.68" shape="233.85,280.79 233.80,274.12"/>
    </edge>
    <edge id=":238_16" function="internal">
        <lane id=":238_16_0" index="0" speed="8.84" length="16.16" shape="233.80,274.12 235.98,269.91 240.39,268.17 247.02,268.89"/>
    </edge>
    <edge id=":238_4" function="internal">
        <lane id=":238_4_0" index="0" speed="5.82" length="9.13" shape="245.45,275.10 242.80,274.81 241.03,275.50 240.16,277.19 240.18,279.86"/>
    </edge>
    <edge id=":238_5" function="internal">
        <lane id=":238_5_0" index="0" speed="13.89" length="22.39" shape="245.45,275.10 239.39,273.58 234.77,272.68 230.09,272.40 223.88,272.73"/>
        <lane id=":238_5_1" index="1" speed="13.89" length="22.39" shape="246.24,272.00 240.01,270.46 235.03,269.54 229.99,269.23 223.61,269.54"/>
    </edge>
    <edge id=":238_7" function="internal">
        <lane id=":238_7_0" index="0" speed="8.91" length="4.87" shape="246.24,272.00 241.73,270.17"/>
    </edge>
    <edge id=":238_17" function="internal">
        <lane id=":238_17_0" index="0" speed="8.91" length="17.84" shape="241.73,270.17 240.05,269.49 236.88,265.88 236.74,261.16 239.63,255.33"/>
    </edge>
    <edge id=":238_8" function="internal">
        <lane id=":238_8_0" index="0" speed="5.95" length="9.40" shape="244.90,258.96 243.74,261.34 243.84,263.26 245.19,264.75 247.81,265.79"/>
    </edge>
    <edge id=":238_9" function="internal">
        <lane id=":238_9_0" index="0" speed="13.89" length="23.36" shape="244.90,258.96 241.56,264.31 239.86,268.79 239.51,273.58 240.18,279.86"/>
        <lane id=":238_9_1" index="1" speed="13.89" length="23.36" shape="242.26,257.15 238.84,262.85 236.96,268.11 236.42,273.69 237.02,280.33"/>
    </edge>
    <edge id=":238_11" function="internal">
        <lane id=":238_11_0" index="0" speed="13.89" length="4.43" shape="242.26,257.15 239.47,260.58"/>
    </edge>
    <edge id=":238_18" function="internal">
        <lane id=":238_18_0" index="0" speed="13.89" length="18.71" shape="239.47,260.58 238.12,262.23 233.64,265.99 228.80,268.43 223.61,269.54"/>
    </edge>
    <edge id=":238_12" function="internal">
        <lane id=":238_12_0" index="0" speed="12.61" length="17.48" shape="223.08,263.16 226.84,262.32 230.41,260.43 233.80,257.49 236.99,253.51"/>
    </edge>
    <edge id=":238_13" function="internal">
        <lane id=":238_13_0" index="0" speed="13.89" length="24.49" shape="223.08,263.16 229.78,262.88 235.54,263.24 241.26,264.23 247.81,265.79"/>
        <lane id=":238_13_1" index="1" speed="13.89" length="24.49" shape="223.34,266.35 229.88,266.05 235.28,266.39 240.63,267.34 247.02,268.89"/>
    </edge>
    <edge id=":238_15" function="internal">
        <lane id=":238_15_0" index="0" speed="10.05" length="4.79" shape="223.34,266.35 228.11,266.83"/>
    </edge>
    <edge id=":238_19" function="internal">
        <lane id=":238_19_0" index="0" speed="10.05" length="17.11" shape="228.11,266.83 228.50,266.86 232.50,269.36 235.34,273.85 237.02,280.33"/>
    </edge>
    <edge id=":240_0" function="internal">
        <lane id=":240_0_0" index="0" speed="3.98" length="3.91" shape="1078.75,293.36 1077.80,292.65 1077.03,292.56 1076.46,293.07 1076.07,294.19"/>
        <lane id=":240_0_1" index="1" speed="6.23" length="11.73" shape="1080.97,291.06 1078.12,288.94 1075.83,288.65 1074.10,290.18 1072.94,293.54"/>
    </edge>
    <edge id=":240_2" function="internal">
        <lane id=":240_2_0" index="0" speed="8.85" length="25.20" shape="1066.67,292.25 1069.43,285.77 1073.93,282.51 1079.49,282.66 1085.42,286.45"/>
        <lane id=":240_2_1" index="1" speed="7.86" length="19.54" shape="1069.80,292.89 1071.74,287.30 1074.62,284.74 1078.44,285.23 1083.19,288.76"/>
    </edge>
    <edge id=":246_0" function="internal">
        <lane id=":246_0_0" index="0" speed="8.29" length="15.87" shape="1161.36,383.43 1160.03,379.68 1157.56,377.33 1153.96,376.40 1149.22,376.87"/>
    </edge>
    <edge id=":246_1" function="internal">
        <lane id=":246_1_0" index="0" speed="13.89" length="27.01" shape="1161.36,383.43 1159.72,376.77 1157.21,371.19 1153.68,366.17 1148.94,361.14"/>
        <lane id=":246_1_1" index="1" speed="13.89" length="27.01" shape="1164.51,382.89 1162.73,375.95 1159.90,369.77 1156.05,364.14 1151.16,358.84"/>
    </edge>
    <edge id=":246_3" function="internal">
        <lane id=":246_3_0" index="0" speed="8.82" length="3.13" shape="1164.51,382.89 1164.41,379.77"/>
    </edge>
    <edge id=":246_16" function="internal">
        <lane id=":246_16_0" index="0" speed="8.82" length="20.21" shape="1164.41,379.77 1164.29,376.01 1166.42,371.73 1170.89,370.04 1177.72,370.96"/>
    </edge>
    <edge id=":246_4" function="internal">
        <lane id=":246_4_0" index="0" speed="5.76" length="9.16" shape="1176.01,377.13 1173.33,376.77 1171.57,377.43 1170.73,379.11 1170.82,381.81"/>
    </edge>
    <edge id=":246_5" function="internal">
        <lane id=":246_5_0" index="0" speed="13.89" length="27.08" shape="1176.01,377.13 1169.13,375.66 1162.66,375.19 1156.17,375.62 1149.22,376.87"/>
        <lane id=":246_5_1" index="1" speed="13.89" length="28.62" shape="1176.86,374.05 1169.74,372.57 1162.74,372.08 1155.72,372.50 1148.53,373.74"/>
    </edge>
    <edge id=":246_7" function="internal">
        <lane id=":246_7_0" index="0" speed="13.89" length="30.15" shape="1176.86,374.05 1169.79,371.52 1163.10,368.04 1156.86,363.77 1151.16,358.84"/>
    </edge>
    <edge id=":246_8" function="internal">
        <lane id=":246_8_0" index="0" speed="13.89" length="27.80" shape="1155.61,354.23 1160.88,358.92 1166.17,362.66 1171.93,365.60 1178.57,367.88"/>
        <lane id=":246_8_1" index="1" speed="13.89" length="27.80" shape="1153.38,356.54 1158.87,361.34 1164.64,365.35 1170.86,368.56 1177.72,370.96"/>
    </edge>
    <edge id=":246_10" function="internal">
        <lane id=":246_10_0" index="0" speed="13.89" length="29.97" shape="1153.38,356.54 1158.41,362.11 1162.59,368.35 1165.74,375.14 1167.67,382.35"/>
    </edge>
    <edge id=":246_11" function="internal">
        <lane id=":246_11_0" index="0" speed="8.81" length="7.80" shape="1153.38,356.54 1158.18,362.53 1158.20,362.65"/>
    </edge>
    <edge id=":246_17" function="internal">
        <lane id=":246_17_0" index="0" speed="8.81" length="17.42" shape="1158.20,362.65 1158.97,367.40 1155.75,371.14 1148.53,373.74"/>
    </edge>
    <edge id=":246_12" function="internal">
        <lane id=":246_12_0" index="0" speed="5.61" length="9.31" shape="1147.15,367.50 1149.81,366.53 1151.00,365.15 1150.71,363.35 1148.94,361.14"/>
    </edge>
    <edge id=":246_13" function="internal">
        <lane id=":246_13_0" index="0" speed="13.89" length="30.93" shape="1147.15,367.50 1154.82,366.27 1162.91,365.87 1170.97,366.39 1178.57,367.88"/>
        <lane id=":246_13_1" index="1" speed="13.89" length="30.93" shape="1147.84,370.62 1155.27,369.39 1162.83,368.98 1170.36,369.48 1177.72,370.96"/>
    </edge>
    <edge id=":246_15" function="internal">
        <lane id=":246_15_0" index="0" speed="10.58" length="7.71" shape="1147.84,370.62 1155.52,369.93"/>
    </edge>
    <edge id=":246_18" function="internal">
        <lane id=":246_18_0" index="0" speed="10.58" length="18.84" shape="1155.52,369.93 1161.38,371.65 1165.43,375.79 1167.67,382.35"/>
    </edge>
    <edge id=":250_0" function="internal">
        <lane id=":250_0_0" index="0" speed="3.65" length="4.67" shape="1473.10,563.31 1474.44,563.87 1474.98,564.57 1474.74,565.44 1473.72,566.45"/>
    </edge>
    <edge id=":252_0" function="internal">
        <lane id=":252_0_0" index="0" speed="4.05" length="1.59" shape="1257.57,400.50 1257.40,400.13 1257.16,399.83 1256.85,399.60 1256.47,399.45"/>
        <lane id=":252_0_1" index="1" speed="6.35" length="4.76" shape="1260.61,399.53 1260.11,398.40 1259.40,397.50 1258.47,396.83 1257.33,396.37"/>
    </edge>
    <edge id=":252_2" function="internal">
        <lane id=":252_2_0" index="0" speed="9.40" length="11.10" shape="1259.04,390.20 1261.70,391.27 1263.86,392.85 1265.53,394.95 1266.71,397.57"/>
        <lane id=":252_2_1" index="1" speed="8.02" length="7.93" shape="1258.18,393.29 1260.08,394.05 1261.63,395.18 1262.82,396.68 1263.66,398.55"/>
    </edge>
    <edge id=":254_0" function="internal">
        <lane id=":254_0_0" index="0" speed="3.65" length="4.67" shape="1470.97,766.22 1471.12,767.66 1470.77,768.48 1469.90,768.68 1468.51,768.28"/>
    </edge>
    <edge id=":276_0" function="internal">
        <lane id=":276_0_0" index="0" speed="13.89" length="20.97" shape="1203.48,568.59 1183.04,564.50"/>
        <lane id=":276_0_1" index="1" speed="13.89" length="20.97" shape="1204.26,565.49 1183.58,561.34"/>
    </edge>
    <edge id=":276_2" function="internal">
        <lane id=":276_2_0" index="0" speed="11.50" length="3.19" shape="1204.26,565.49 1201.35,564.17"/>
    </edge>
    <edge id=":276_9" function="internal">
        <lane id=":276_9_0" index="0" speed="11.50" length="17.65" shape="1201.35,564.17 1200.19,563.65 1196.95,560.35 1194.53,555.59 1192.93,549.38"/>
    </edge>
    <edge id=":276_3" function="internal">
        <lane id=":276_3_0" index="0" speed="9.32" length="13.44" shape="1199.24,548.30 1200.27,552.65 1201.71,555.92 1203.55,558.13 1205.80,559.28"/>
        <lane id=":276_3_1" index="1" speed="10.47" length="17.13" shape="1196.08,548.84 1197.40,554.12 1199.33,558.14 1201.87,560.89 1205.03,562.38"/>
    </edge>
    <edge id=":276_5" function="internal">
        <lane id=":276_5_0" index="0" speed="8.87" length="22.25" shape="1196.08,548.84 1196.27,555.28 1194.25,559.51 1190.02,561.53 1183.58,561.34"/>
    </edge>
    <edge id=":276_6" function="internal">
        <lane id=":276_6_0" index="0" speed="5.90" length="9.11" shape="1184.66,555.04 1187.29,555.11 1189.02,554.28 1189.85,552.55 1189.78,549.92"/>
    </edge>
    <edge id=":276_7" function="internal">
        <lane id=":276_7_0" index="0" speed="13.89" length="21.44" shape="1184.66,555.04 1205.80,559.28"/>
        <lane id=":276_7_1" index="1" speed="13.89" length="21.44" shape="1184.12,558.19 1205.03,562.38"/>
    </edge>
    <edge id=":278_0" function="internal">
        <lane id=":278_0_0" index="0" speed="3.65" length="4.67" shape="308.76,1100.05 309.03,1101.47 308.75,1102.32 307.90,1102.60 306.48,1102.31"/>
    </edge>
    <edge id=":280_0" function="internal">
        <lane id=":280_0_0" index="0" speed="9.14" length="26.13" shape="5.61,1129.44 0.15,1123.85 -1.25,1118.79 1.42,1114.28 8.15,1110.30"/>
        <lane id=":280_0_1" index="1" speed="7.81" length="18.67" shape="7.59,1126.92 3.68,1122.93 2.68,1119.32 4.59,1116.09 9.40,1113.25"/>
    </edge>
    <edge id=":280_2" function="internal">
        <lane id=":280_2_0" index="0" speed="3.96" length="3.73" shape="11.89,1119.15 10.93,1119.71 10.55,1120.36 10.75,1121.08 11.53,1121.88"/>
        <lane id=":280_2_1" index="1" speed="6.19" length="11.20" shape="10.64,1116.20 7.76,1117.90 6.61,1119.84 7.21,1122.00 9.56,1124.40"/>
    </edge>
    <edge id=":282_0" function="internal">
        <lane id=":282_0_0" index="0" speed="3.65" length="4.67" shape="98.45,906.33 98.09,904.93 98.33,904.07 99.16,903.74 100.59,903.95"/>
    </edge>
    <edge id=":29_0" function="internal">
        <lane id=":29_0_0" index="0" speed="13.89" length="26.62" shape="450.14,570.69 448.02,577.24 446.72,583.25 445.98,589.39 445.56,596.28"/>
        <lane id=":29_0_1" index="1" speed="13.89" length="26.62" shape="447.14,569.58 444.99,576.28 443.62,582.63 442.81,589.09 442.37,596.14"/>
    </edge>
    <edge id=":29_2" function="internal">
        <lane id=":29_2_0" index="0" speed="13.89" length="4.77" shape="447.14,569.58 445.04,573.85"/>
    </edge>
    <edge id=":29_3" function="internal">
        <lane id=":29_3_0" index="0" speed="9.30" length="3.39" shape="447.14,569.58 445.45,572.52"/>
    </edge>
    <edge id=":29_16" function="internal">
        <lane id=":29_16_0" index="0" speed="13.89" length="23.10" shape="445.04,573.85 444.00,575.96 439.84,581.25 434.71,585.72 428.67,589.67"/>
    </edge>
    <edge id=":29_17" function="internal">
        <lane id=":29_17_0" index="0" speed="9.30" length="19.55" shape="445.45,572.52 444.15,574.79 440.07,577.23 434.90,576.90 428.62,573.80"/>
    </edge>
    <edge id=":29_4" function="internal">
        <lane id=":29_4_0" index="0" speed="6.58" length="10.85" shape="432.14,568.45 435.29,570.09 437.84,570.45 439.79,569.54 441.14,567.36"/>
    </edge>
    <edge id=":29_5" function="internal">
        <lane id=":29_5_0" index="0" speed="13.89" length="32.39" shape="432.14,568.45 438.31,573.70 442.61,580.09 445.03,587.61 445.56,596.28"/>
        <lane id=":29_5_1" index="1" speed="13.89" length="29.07" shape="430.38,571.13 435.90,575.82 439.74,581.56 441.89,588.33 442.37,596.14"/>
    </edge>
    <edge id=":29_7" function="internal">
        <lane id=":29_7_0" index="0" speed="8.99" length="24.60" shape="430.38,571.13 435.56,575.76 437.01,580.40 434.71,585.04 428.67,589.67"/>
    </edge>
    <edge id=":29_8" function="internal">
        <lane id=":29_8_0" index="0" speed="6.02" length="10.23" shape="425.43,584.15 428.12,582.15 429.26,580.20 428.84,578.31 426.87,576.48"/>
    </edge>
    <edge id=":29_9" function="internal">
        <lane id=":29_9_0" index="0" speed="13.89" length="24.69" shape="425.43,584.15 431.04,580.71 435.22,577.38 438.43,573.23 441.14,567.36"/>
        <lane id=":29_9_1" index="1" speed="13.89" length="24.69" shape="427.05,586.91 432.87,583.22 437.53,579.31 441.22,574.59 444.14,568.47"/>
    </edge>
    <edge id=":29_11" function="internal">
        <lane id=":29_11_0" index="0" speed="8.81" length="25.06" shape="427.05,586.91 434.06,583.94 438.95,584.49 441.72,588.55 442.37,596.14"/>
    </edge>
    <edge id=":29_12" function="internal">
        <lane id=":29_12_0" index="0" speed="5.62" length="9.30" shape="435.97,595.86 435.73,593.04 434.70,591.53 432.89,591.33 430.29,592.43"/>
    </edge>
    <edge id=":29_13" function="internal">
        <lane id=":29_13_0" index="0" speed="13.31" length="24.23" shape="435.97,595.86 435.79,588.20 434.50,581.97 432.11,577.17 428.62,573.80"/>
    </edge>
    <edge id=":29_14" function="internal">
        <lane id=":29_14_0" index="0" speed="13.89" length="28.59" shape="435.97,595.86 436.48,588.51 437.42,581.38 438.93,574.36 441.14,567.36"/>
        <lane id=":29_14_1" index="1" speed="13.89" length="28.59" shape="439.17,596.00 439.64,588.80 440.52,582.00 441.96,575.32 444.14,568.47"/>
    </edge>
    <edge id=":35_0" function="internal">
        <lane id=":35_0_0" index="0" speed="5.51" length="9.53" shape="538.75,253.79 536.62,251.70 534.90,251.25 533.58,252.45 532.67,255.29"/>
    </edge>
    <edge id=":35_1" function="internal">
        <lane id=":35_1_0" index="0" speed="11.39" length="25.39" shape="538.75,253.79 533.35,248.29 527.89,245.20 522.37,244.52 516.78,246.24"/>
    </edge>
    <edge id=":35_2" function="internal">
        <lane id=":35_2_0" index="0" speed="13.89" length="28.37" shape="538.75,253.79 534.22,248.02 530.06,242.22 526.41,236.14 523.37,229.51"/>
        <lane id=":35_2_1" index="1" speed="13.89" length="28.37" shape="541.25,251.79 536.79,246.15 532.81,240.65 529.32,234.86 526.35,228.36"/>
    </edge>
    <edge id=":35_4" function="internal">
        <lane id=":35_4_0" index="0" speed="13.89" length="26.43" shape="532.33,226.06 535.14,232.29 538.29,237.50 541.94,242.42 546.24,247.80"/>
        <lane id=":35_4_1" index="1" speed="13.89" length="26.43" shape="529.34,227.21 532.23,233.58 535.55,239.07 539.37,244.28 543.75,249.79"/>
    </edge>
    <edge id=":35_6" function="internal">
        <lane id=":35_6_0" index="0" speed="13.89" length="4.20" shape="529.34,227.21 530.41,231.27"/>
    </edge>
    <edge id=":35_7" function="internal">
        <lane id=":35_7_0" index="0" speed="10.93" length="2.58" shape="529.34,227.21 529.70,229.76"/>
    </edge>
    <edge id=":35_16" function="internal">
        <lane id=":35_16_0" index="0" speed="13.89" length="23.68" shape="530.41,231.27 531.15,234.06 531.49,240.77 530.80,247.56 529.53,254.69"/>
    </edge>
    <edge id=":35_17" function="internal">
        <lane id=":35_17_0" index="0" speed="10.93" length="22.47" shape="529.70,229.76 530.06,232.30 528.20,237.17 523.78,241.82 516.78,246.24"/>
    </edge>
    <edge id=":35_8" function="internal">
        <lane id=":35_8_0" index="0" speed="8.76" length="15.72" shape="513.82,240.57 518.73,237.63 521.96,234.81 523.50,232.10 523.37,229.51"/>
    </edge>
    <edge id=":35_9" function="internal">
        <lane id=":35_9_0" index="0" speed="13.58" length="36.47" shape="513.82,240.57 522.90,237.34 531.33,237.48 539.11,240.96 546.24,247.80"/>
        <lane id=":35_9_1" index="1" speed="12.74" length="32.01" shape="515.30,243.40 523.25,240.59 530.65,240.71 537.48,243.78 543.75,249.79"/>
    </edge>
    <edge id=":35_11" function="internal">
        <lane id=":35_11_0" index="0" speed="8.37" length="23.65" shape="515.30,243.40 521.57,241.81 526.49,243.58 529.37,248.09 529.53,254.69"/>
    </edge>
    <edge id=":35_12" function="internal">
        <lane id=":35_12_0" index="0" speed="5.64" length="9.85" shape="523.25,253.48 523.50,250.29 522.75,248.49 521.00,248.09 518.26,249.08"/>
    </edge>
    <edge id=":35_13" function="internal">
        <lane id=":35_13_0" index="0" speed="13.89" length="25.27" shape="523.25,253.48 524.57,246.90 525.36,241.31 525.13,235.81 523.37,229.51"/>
        <lane id=":35_13_1" index="1" speed="13.89" length="25.27" shape="526.39,254.08 527.69,247.23 528.43,241.04 528.14,234.93 526.35,228.36"/>
    </edge>
    <edge id=":35_15" function="internal">
        <lane id=":35_15_0" index="0" speed="8.26" length="23.39" shape="526.39,254.08 529.02,248.21 533.45,245.37 538.68,245.82 543.75,249.79"/>
    </edge>
    <edge id=":380_0" function="internal">
        <lane id=":380_0_0" index="0" speed="7.11" length="9.54" shape="177.61,1259.27 174.97,1258.75 172.73,1259.05 170.88,1260.17 169.42,1262.12"/>
    </edge>
    <edge id=":380_1" function="internal">
        <lane id=":380_1_0" index="0" speed="13.89" length="24.66" shape="177.61,1259.27 171.31,1256.88 166.11,1254.22 161.22,1250.98 155.83,1246.89"/>
        <lane id=":380_1_1" index="1" speed="13.89" length="24.66" shape="178.61,1256.24 172.46,1253.92 167.60,1251.44 163.04,1248.38 157.80,1244.37"/>
    </edge>
    <edge id=":380_3" function="internal">
        <lane id=":380_3_0" index="0" speed="10.09" length="4.81" shape="178.61,1256.24 174.40,1253.92"/>
    </edge>
    <edge id=":380_16" function="internal">
        <lane id=":380_16_0" index="0" speed="10.09" length="17.22" shape="174.40,1253.92 174.08,1253.74 171.38,1249.84 170.54,1244.55 171.53,1237.87"/>
    </edge>
    <edge id=":380_4" function="internal">
        <lane id=":380_4_0" index="0" speed="7.65" length="12.25" shape="177.73,1239.48 177.03,1243.50 177.29,1246.63 178.48,1248.84 180.62,1250.16"/>
    </edge>
    <edge id=":380_5" function="internal">
        <lane id=":380_5_0" index="0" speed="13.89" length="23.81" shape="177.73,1239.48 176.03,1245.86 174.40,1251.12 172.36,1256.22 169.42,1262.12"/>
        <lane id=":380_5_1" index="1" speed="13.89" length="23.81" shape="174.63,1238.67 172.98,1244.94 171.44,1249.96 169.49,1254.82 166.60,1260.61"/>
    </edge>
    <edge id=":380_7" function="internal">
        <lane id=":380_7_0" index="0" speed="8.83" length="5.19" shape="174.63,1238.67 172.64,1243.47"/>
    </edge>
    <edge id=":380_17" function="internal">
        <lane id=":380_17_0" index="0" speed="8.83" length="17.81" shape="172.64,1243.47 172.05,1244.91 168.39,1247.93 163.64,1247.75 157.80,1244.37"/>
    </edge>
    <edge id=":380_8" function="internal">
        <lane id=":380_8_0" index="0" speed="5.80" length="9.14" shape="161.74,1239.33 164.06,1240.67 165.95,1240.74 167.41,1239.54 168.43,1237.06"/>
    </edge>
    <edge id=":380_9" function="internal">
        <lane id=":380_9_0" index="0" speed="13.89" length="22.48" shape="161.74,1239.33 166.68,1243.18 170.58,1245.88 174.77,1248.01 180.62,1250.16"/>
        <lane id=":380_9_1" index="1" speed="13.89" length="22.48" shape="159.77,1241.85 164.86,1245.78 169.09,1248.66 173.62,1250.97 179.62,1253.20"/>
    </edge>
    <edge id=":380_11" function="internal">
        <lane id=":380_11_0" index="0" speed="10.50" length="6.53" shape="159.77,1241.85 164.50,1246.35"/>
    </edge>
    <edge id=":380_18" function="internal">
        <lane id=":380_18_0" index="0" speed="10.50" length="15.35" shape="164.50,1246.35 164.66,1246.51 167.43,1251.19 168.07,1255.89 166.60,1260.61"/>
    </edge>
    <edge id=":380_12" function="internal">
        <lane id=":380_12_0" index="0" speed="8.16" length="12.86" shape="160.96,1257.59 161.58,1255.15 160.94,1252.56 159.02,1249.80 155.83,1246.89"/>
    </edge>
    <edge id=":380_13" function="internal">
        <lane id=":380_13_0" index="0" speed="13.89" length="22.30" shape="160.96,1257.59 163.76,1252.02 165.52,1247.65 166.87,1243.11 168.43,1237.06"/>
        <lane id=":380_13_1" index="1" speed="13.89" length="22.30" shape="163.78,1259.10 166.63,1253.42 168.48,1248.81 169.92,1244.03 171.53,1237.87"/>
    </edge>
    <edge id=":380_15" function="internal">
        <lane id=":380_15_0" index="0" speed="9.72" length="4.16" shape="163.78,1259.10 166.25,1255.75"/>
    </edge>
    <edge id=":380_19" function="internal">
        <lane id=":380_19_0" index="0" speed="9.72" length="14.46" shape="166.25,1255.75 166.67,1255.18 170.27,1252.89 174.59,1252.23 179.62,1253.20"/>
    </edge>
    <edge id=":382_0" function="internal">
        <lane id=":382_0_0" index="0" speed="8.02" length="13.02" shape="632.13,1505.71 630.42,1502.03 628.29,1499.62 625.75,1498.45 622.80,1498.54"/>
    </edge>
    <edge id=":382_1" function="internal">
        <lane id=":382_1_0" index="0" speed="13.89" length="24.33" shape="632.13,1505.71 624.66,1482.45"/>
        <lane id=":382_1_1" index="1" speed="13.89" length="24.33" shape="635.15,1504.65 627.74,1481.57"/>
    </edge>
    <edge id=":382_3" function="internal">
        <lane id=":382_3_0" index="0" speed="8.85" length="6.21" shape="635.15,1504.65 633.93,1498.56"/>
    </edge>
    <edge id=":382_16" function="internal">
        <lane id=":382_16_0" index="0" speed="8.85" length="16.41" shape="633.93,1498.56 633.86,1498.19 635.19,1493.66 639.13,1491.06 645.68,1490.39"/>
    </edge>
    <edge id=":382_4" function="internal">
        <lane id=":382_4_0" index="0" speed="5.85" length="9.12" shape="645.44,1496.79 642.80,1497.05 641.21,1498.10 640.67,1499.93 641.19,1502.54"/>
    </edge>
    <edge id=":382_5" function="internal">
        <lane id=":382_5_0" index="0" speed="13.89" length="23.22" shape="645.44,1496.79 639.06,1496.59 634.03,1496.69 629.05,1497.28 622.80,1498.54"/>
        <lane id=":382_5_1" index="1" speed="13.89" length="23.22" shape="645.56,1493.59 639.05,1493.40 633.74,1493.53 628.47,1494.15 622.09,1495.42"/>
    </edge>
    <edge id=":382_7" function="internal">
        <lane id=":382_7_0" index="0" speed="11.51" length="5.95" shape="645.56,1493.59 639.67,1492.73"/>
    </edge>
    <edge id=":382_17" function="internal">
        <lane id=":382_17_0" index="0" speed="11.51" length="17.17" shape="639.67,1492.73 638.99,1492.63 633.84,1490.31 630.08,1486.62 627.74,1481.57"/>
    </edge>
    <edge id=":382_8" function="internal">
        <lane id=":382_8_0" index="0" speed="9.37" length="15.05" shape="633.89,1479.81 635.39,1482.90 637.87,1485.16 641.35,1486.59 645.80,1487.19"/>
    </edge>
    <edge id=":382_9" function="internal">
        <lane id=":382_9_0" index="0" speed="13.89" length="23.97" shape="633.89,1479.81 641.19,1502.54"/>
        <lane id=":382_9_1" index="1" speed="13.89" length="23.97" shape="630.82,1480.69 638.17,1503.59"/>
    </edge>
    <edge id=":382_11" function="internal">
        <lane id=":382_11_0" index="0" speed="9.17" length="4.10" shape="630.82,1480.69 631.37,1484.74"/>
    </edge>
    <edge id=":382_18" function="internal">
        <lane id=":382_18_0" index="0" speed="9.17" length="15.69" shape="631.37,1484.74 631.56,1486.10 630.35,1490.36 627.19,1493.47 622.09,1495.42"/>
    </edge>
    <edge id=":382_12" function="internal">
        <lane id=":382_12_0" index="0" speed="6.39" length="9.04" shape="620.68,1489.18 623.01,1488.29 624.45,1486.87 625.00,1484.92 624.66,1482.45"/>
    </edge>
    <edge id=":382_13" function="internal">
        <lane id=":382_13_0" index="0" speed="13.89" length="24.88" shape="620.68,1489.18 627.31,1487.88 633.15,1487.21 639.03,1487.03 645.80,1487.19"/>
        <lane id=":382_13_1" index="1" speed="13.89" length="24.88" shape="621.38,1492.30 627.89,1491.02 633.44,1490.37 639.04,1490.22 645.68,1490.39"/>
    </edge>
    <edge id=":382_15" function="internal">
        <lane id=":382_15_0" index="0" speed="10.39" length="5.02" shape="621.38,1492.30 626.39,1492.02"/>
    </edge>
    <edge id=":382_19" function="internal">
        <lane id=":382_19_0" index="0" speed="10.39" length="17.47" shape="626.39,1492.02 626.89,1491.99 631.53,1493.78 635.29,1497.64 638.17,1503.59"/>
    </edge>
    <edge id=":388_0" function="internal">
        <lane id=":388_0_0" index="0" speed="5.87" length="9.12" shape="707.22,1200.69 706.48,1198.15 705.16,1196.77 703.27,1196.55 700.79,1197.49"/>
    </edge>
    <edge id=":388_1" function="internal">
        <lane id=":388_1_0" index="0" speed="13.89" length="24.94" shape="707.22,1200.69 706.07,1194.18 704.52,1188.88 702.24,1183.85 698.88,1178.15"/>
        <lane id=":388_1_1" index="1" speed="13.89" length="24.94" shape="710.39,1200.24 709.16,1193.53 707.46,1187.80 705.02,1182.33 701.59,1176.44"/>
    </edge>
    <edge id=":388_3" function="internal">
        <lane id=":388_3_0" index="0" speed="13.89" length="4.22" shape="710.39,1200.24 710.32,1196.02"/>
    </edge>
    <edge id=":388_4" function="internal">
        <lane id=":388_4_0" index="0" speed="10.23" length="3.29" shape="710.39,1200.24 710.50,1196.95"/>
    </edge>
    <edge id=":388_26" function="internal">
        <lane id=":388_26_0" index="0" speed="13.89" length="25.56" shape="710.32,1196.02 710.26,1192.84 711.82,1185.62 714.77,1178.75 718.78,1172.39"/>
    </edge>
    <edge id=":388_27" function="internal">
        <lane id=":388_27_0" index="0" speed="10.23" length="22.97" shape="710.50,1196.95 710.61,1193.69 713.44,1188.99 718.87,1186.13 726.90,1185.12"/>
    </edge>
    <edge id=":388_5" function="internal">
        <lane id=":388_5_0" index="0" speed="7.84" length="14.96" shape="726.96,1191.52 722.07,1192.05 718.73,1193.53 716.95,1195.95 716.72,1199.32"/>
    </edge>
    <edge id=":388_6" function="internal">
        <lane id=":388_6_0" index="0" speed="13.89" length="27.93" shape="726.96,1191.52 719.89,1191.81 713.41,1192.73 707.17,1194.54 700.79,1197.49"/>
        <lane id=":388_6_1" index="1" speed="13.89" length="27.93" shape="726.93,1188.32 719.62,1188.68 712.62,1189.73 705.86,1191.67 699.25,1194.69"/>
    </edge>
    <edge id=":388_8" function="internal">
        <lane id=":388_8_0" index="0" speed="13.89" length="5.14" shape="726.93,1188.32 721.80,1187.90"/>
    </edge>
    <edge id=":388_9" function="internal">
        <lane id=":388_9_0" index="0" speed="8.35" length="2.80" shape="726.93,1188.32 724.19,1187.74"/>
    </edge>
    <edge id=":388_28" function="internal">
        <lane id=":388_28_0" index="0" speed="13.89" length="24.13" shape="721.80,1187.90 718.70,1187.64 711.73,1185.44 706.03,1181.71 701.59,1176.44"/>
    </edge>
    <edge id=":388_29" function="internal">
        <lane id=":388_29_0" index="0" speed="8.35" length="20.42" shape="724.19,1187.74 720.64,1187.00 716.92,1183.39 716.17,1178.27 718.78,1172.39"/>
    </edge>
    <edge id=":388_10" function="internal">
        <lane id=":388_10_0" index="0" speed="5.56" length="9.41" shape="723.93,1176.19 722.51,1178.72 722.53,1180.52 723.98,1181.59 726.86,1181.92"/>
    </edge>
    <edge id=":388_11" function="internal">
        <lane id=":388_11_0" index="0" speed="13.89" length="25.02" shape="723.93,1176.19 720.10,1181.81 717.57,1187.06 716.41,1192.66 716.72,1199.32"/>
    </edge>
    <edge id=":388_12" function="internal">
        <lane id=":388_12_0" index="0" speed="13.89" length="30.98" shape="723.93,1176.19 719.05,1182.23 713.42,1188.05 707.27,1193.26 700.79,1197.49"/>
        <lane id=":388_12_1" index="1" speed="13.89" length="30.98" shape="721.36,1174.29 716.63,1180.19 711.36,1185.70 705.56,1190.60 699.25,1194.69"/>
    </edge>
    <edge id=":388_14" function="internal">
        <lane id=":388_14_0" index="0" speed="9.31" length="25.17" shape="721.36,1174.29 715.85,1180.21 710.73,1182.55 705.97,1181.29 701.59,1176.44"/>
    </edge>
    <edge id=":388_15" function="internal">
        <lane id=":388_15_0" index="0" speed="6.56" length="11.79" shape="707.00,1173.02 708.84,1174.88 710.99,1175.07 713.45,1173.61 716.21,1170.49"/>
    </edge>
    <edge id=":388_16" function="internal">
        <lane id=":388_16_0" index="0" speed="13.03" length="22.75" shape="707.00,1173.02 710.38,1176.97 714.82,1179.77 720.31,1181.42 726.86,1181.92"/>
    </edge>
    <edge id=":388_17" function="internal">
        <lane id=":388_17_0" index="0" speed="13.89" length="27.59" shape="707.00,1173.02 710.57,1179.31 713.33,1185.63 715.35,1192.23 716.72,1199.32"/>
        <lane id=":388_17_1" index="1" speed="13.89" length="27.59" shape="704.29,1174.73 707.79,1180.82 710.39,1186.71 712.26,1192.88 713.56,1199.78"/>
    </edge>
    <edge id=":388_19" function="internal">
        <lane id=":388_19_0" index="0" speed="10.00" length="6.47" shape="704.29,1174.73 706.94,1180.64"/>
    </edge>
    <edge id=":388_30" function="internal">
        <lane id=":388_30_0" index="0" speed="10.00" length="17.33" shape="706.94,1180.64 707.00,1180.76 707.05,1186.09 704.47,1190.74 699.25,1194.69"/>
    </edge>
    <edge id=":388_20" function="internal">
        <lane id=":388_20_0" index="0" speed="7.53" length="13.03" shape="696.16,1189.08 699.01,1186.92 700.41,1184.38 700.37,1181.46 698.88,1178.15"/>
    </edge>
    <edge id=":388_21" function="internal">
        <lane id=":388_21_0" index="0" speed="13.89" length="27.57" shape="696.16,1189.08 702.15,1185.27 707.24,1181.00 711.80,1176.11 716.21,1170.49"/>
        <lane id=":388_21_1" index="1" speed="13.89" length="28.94" shape="697.70,1191.89 703.86,1187.94 709.30,1183.35 714.22,1178.15 718.78,1172.39"/>
    </edge>
    <edge id=":388_23" function="internal">
        <lane id=":388_23_0" index="0" speed="13.89" length="30.68" shape="697.70,1191.89 704.55,1188.31 711.82,1185.13 719.32,1182.84 726.86,1181.92"/>
        <lane id=":388_23_1" index="1" speed="13.89" length="30.68" shape="697.70,1191.89 704.55,1188.81 711.83,1186.73 719.35,1185.54 726.90,1185.12"/>
    </edge>
    <edge id=":388_25" function="internal">
        <lane id=":388_25_0" index="0" speed="8.86" length="6.87" shape="697.70,1191.89 703.80,1189.56 704.14,1189.60"/>
    </edge>
    <edge id=":388_31" function="internal">
        <lane id=":388_31_0" index="0" speed="8.86" length="15.61" shape="704.14,1189.60 708.48,1190.10 711.73,1193.51 713.56,1199.78"/>
    </edge>
    <edge id=":395_0" function="internal">
        <lane id=":395_0_0" index="0" speed="13.89" length="24.10" shape="259.25,480.47 256.57,456.59"/>
        <lane id=":395_0_1" index="1" speed="13.89" length="24.10" shape="262.43,480.16 259.73,456.13"/>
    </edge>
    <edge id=":395_2" function="internal">
        <lane id=":395_2_0" index="0" speed="8.30" length="3.07" shape="262.43,480.16 262.82,477.11"/>
    </edge>
    <edge id=":395_8" function="internal">
        <lane id=":395_8_0" index="0" speed="8.30" length="20.25" shape="262.82,477.11 263.25,473.77 266.61,469.78 271.71,468.66 277.74,470.90"/>
    </edge>
    <edge id=":395_3" function="internal">
        <lane id=":395_3_0" index="0" speed="5.53" length="9.47" shape="274.23,476.25 271.58,474.94 269.80,475.05 268.87,476.58 268.80,479.53"/>
    </edge>
    <edge id=":395_4" function="internal">
        <lane id=":395_4_0" index="0" speed="13.89" length="24.38" shape="275.98,473.58 269.29,468.76 264.35,464.24 261.16,460.03 259.73,456.13"/>
    </edge>
    <edge id=":395_5" function="internal">
        <lane id=":395_5_0" index="0" speed="13.58" length="19.04" shape="266.07,455.19 267.16,457.76 269.77,460.78 273.88,464.27 279.49,468.23"/>
    </edge>
    <edge id=":395_6" function="internal">
        <lane id=":395_6_0" index="0" speed="13.89" length="24.41" shape="266.07,455.19 268.80,479.53"/>
        <lane id=":395_6_1" index="1" speed="13.89" length="24.41" shape="262.90,455.66 265.62,479.84"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" speed="13.89" length="21.78" shape="600.15,733.61 595.73,754.81"/>
        <lane id=":4_0_1" index="1" speed="13.89" length="21.78" shape="597.05,732.80 592.58,754.24"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" speed="12.79" length="3.00" shape="597.05,732.80 595.75,735.50"/>
    </edge>
    <edge id=":4_9" function="internal">
        <lane id=":4_9_0" index="0" speed="12.79" length="18.92" shape="595.75,735.50 595.19,736.66 591.76,740.06 586.77,742.99 580.20,745.45"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" speed="10.79" length="15.44" shape="578.34,739.32 583.35,737.53 587.11,735.58 589.61,733.46 590.86,731.17"/>
        <lane id=":4_3_1" index="1" speed="11.83" length="18.68" shape="579.27,742.38 585.06,740.26 589.44,737.82 592.40,735.06 593.96,731.98"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" speed="8.81" length="23.73" shape="579.27,742.38 586.23,741.27 590.77,742.87 592.89,747.20 592.58,754.24"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" speed="5.72" length="9.19" shape="586.28,753.10 586.40,750.37 585.58,748.70 583.82,748.08 581.13,748.51"/>
    </edge>
    <edge id=":4_7" function="internal">
        <lane id=":4_7_0" index="0" speed="13.89" length="22.28" shape="586.28,753.10 590.86,731.17"/>
        <lane id=":4_7_1" index="1" speed="13.89" length="22.28" shape="589.43,753.67 593.96,731.98"/>
    </edge>
    <edge id=":415_0" function="internal">
        <lane id=":415_0_0" index="0" speed="13.89" length="26.94" shape="297.58,670.25 291.65,673.90 286.44,677.50 281.48,681.43 276.28,686.06"/>
        <lane id=":415_0_1" index="1" speed="13.89" length="26.94" shape="295.96,667.49 289.94,671.20 284.54,674.95 279.39,679.02 274.10,683.72"/>
    </edge>
    <edge id=":415_2" function="internal">
        <lane id=":415_2_0" index="0" speed="13.89" length="5.23" shape="295.96,667.49 291.18,669.61"/>
    </edge>
    <edge id=":415_3" function="internal">
        <lane id=":415_3_0" index="0" speed="8.94" length="4.24" shape="295.96,667.49 292.03,669.08"/>
    </edge>
    <edge id=":415_16" function="internal">
        <lane id=":415_16_0" index="0" speed="13.89" length="23.07" shape="291.18,669.61 289.47,670.37 282.77,671.53 275.87,670.95 268.76,668.65"/>
    </edge>
    <edge id=":415_17" function="internal">
        <lane id=":415_17_0" index="0" speed="8.94" length="19.67" shape="292.03,669.08 289.63,670.06 284.86,669.41 281.66,665.55 280.02,658.48"/>
    </edge>
    <edge id=":415_4" function="internal">
        <lane id=":415_4_0" index="0" speed="5.96" length="9.84" shape="286.39,657.85 287.06,660.89 288.34,662.58 290.23,662.94 292.73,661.97"/>
    </edge>
    <edge id=":415_5" function="internal">
        <lane id=":415_5_0" index="0" speed="13.89" length="31.08" shape="286.39,657.85 286.40,666.08 284.71,673.52 281.34,680.18 276.28,686.06"/>
        <lane id=":415_5_1" index="1" speed="13.89" length="28.13" shape="283.21,658.17 283.22,665.63 281.70,672.38 278.66,678.41 274.10,683.72"/>
    </edge>
    <edge id=":415_7" function="internal">
        <lane id=":415_7_0" index="0" speed="8.81" length="24.21" shape="283.21,658.17 282.95,665.42 280.46,669.58 275.73,670.66 268.76,668.65"/>
    </edge>
    <edge id=":415_8" function="internal">
        <lane id=":415_8_0" index="0" speed="5.68" length="9.23" shape="271.33,662.79 273.99,663.56 275.79,663.15 276.74,661.56 276.84,658.80"/>
    </edge>
    <edge id=":415_9" function="internal">
        <lane id=":415_9_0" index="0" speed="13.56" length="22.25" shape="271.33,662.79 276.96,664.62 282.40,665.09 287.65,664.21 292.73,661.97"/>
        <lane id=":415_9_1" index="1" speed="13.89" length="25.28" shape="270.05,665.72 276.41,667.79 282.59,668.31 288.56,667.29 294.35,664.73"/>
    </edge>
    <edge id=":415_11" function="internal">
        <lane id=":415_11_0" index="0" speed="8.99" length="23.85" shape="270.05,665.72 276.26,669.46 279.01,673.71 278.29,678.46 274.10,683.72"/>
    </edge>
    <edge id=":415_12" function="internal">
        <lane id=":415_12_0" index="0" speed="6.04" length="10.02" shape="269.74,679.03 271.37,676.92 271.53,674.98 270.23,673.20 267.47,671.58"/>
    </edge>
    <edge id=":415_13" function="internal">
        <lane id=":415_13_0" index="0" speed="13.89" length="23.77" shape="269.74,679.03 274.61,673.82 277.95,668.66 279.75,663.54 280.02,658.48"/>
    </edge>
    <edge id=":415_14" function="internal">
        <lane id=":415_14_0" index="0" speed="13.89" length="28.33" shape="269.74,679.03 275.21,674.20 280.75,669.84 286.53,665.81 292.73,661.97"/>
        <lane id=":415_14_1" index="1" speed="13.89" length="28.33" shape="271.92,681.37 277.30,676.61 282.65,672.40 288.23,668.51 294.35,664.73"/>
    </edge>
    <edge id=":419_0" function="internal">
        <lane id=":419_0_0" index="0" speed="3.92" length="2.30" shape="638.43,6.71 638.16,6.16 637.77,5.79 637.27,5.62 636.65,5.64"/>
        <lane id=":419_0_1" index="1" speed="6.11" length="6.91" shape="641.47,5.71 640.65,4.04 639.49,2.95 637.98,2.43 636.12,2.48"/>
    </edge>
    <edge id=":419_2" function="internal">
        <lane id=":419_2_0" index="0" speed="9.01" length="16.12" shape="635.07,-3.83 639.40,-3.95 642.92,-2.74 645.64,-0.19 647.55,3.70"/>
        <lane id=":419_2_1" index="1" speed="7.69" length="11.51" shape="635.60,-0.68 638.69,-0.76 641.21,0.11 643.15,1.93 644.51,4.71"/>
    </edge>
    <edge id=":421_0" function="internal">
        <lane id=":421_0_0" index="0" speed="3.65" length="4.67" shape="840.32,259.10 840.91,260.41 840.82,261.30 840.06,261.77 838.62,261.80"/>
    </edge>
    <edge id=":428_0" function="internal">
        <lane id=":428_0_0" index="0" speed="13.89" length="1.26" shape="350.93,105.38 350.77,105.48 350.67,105.56 350.59,105.66 350.48,105.81"/>
        <lane id=":428_0_1" index="1" speed="9.16" length="1.26" shape="349.19,102.69 348.72,103.00 348.42,103.25 348.17,103.54 347.84,104.00"/>
    </edge>
    <edge id=":428_2" function="internal">
        <lane id=":428_2_0" index="0" speed="13.79" length="3.79" shape="342.58,100.36 343.33,99.30 343.92,98.61 344.62,98.04 345.71,97.32"/>
        <lane id=":428_2_1" index="1" speed="11.70" length="3.79" shape="345.21,102.18 345.75,101.42 346.17,100.93 346.67,100.52 347.45,100.00"/>
    </edge>
    <edge id=":435_0" function="internal">
        <lane id=":435_0_0" index="0" speed="3.65" length="4.67" shape="43.14,284.64 41.88,283.95 41.42,283.18 41.75,282.35 42.88,281.46"/>
    </edge>
    <edge id=":464_0" function="internal">
        <lane id=":464_0_0" index="0" speed="3.65" length="4.67" shape="1016.40,532.81 1015.35,531.82 1015.09,530.96 1015.62,530.24 1016.94,529.65"/>
    </edge>
    <edge id=":470_0" function="internal">
        <lane id=":470_0_0" index="0" speed="3.65" length="4.67" shape="367.34,1315.21 368.23,1316.35 368.36,1317.23 367.73,1317.87 366.34,1318.25"/>
    </edge>
    <edge id=":480_0" function="internal">
        <lane id=":480_0_0" index="0" speed="3.65" length="4.67" shape="115.29,1356.45 114.02,1357.13 113.12,1357.10 112.61,1356.37 112.47,1354.93"/>
    </edge>
    <edge id=":484_0" function="internal">
        <lane id=":484_0_0" index="0" speed="3.65" length="4.67" shape="813.77,1496.79 814.94,1497.64 815.31,1498.45 814.88,1499.24 813.65,1499.99"/>
    </edge>
    <edge id=":486_0" function="internal">
        <lane id=":486_0_0" index="0" speed="3.65" length="4.67" shape="527.61,1516.83 526.27,1516.32 525.70,1515.62 525.91,1514.75 526.91,1513.71"/>
    </edge>
    <edge id=":494_0" function="internal">
        <lane id=":494_0_0" index="0" speed="3.65" length="4.67" shape="670.86,1597.07 670.50,1598.47 669.88,1599.11 668.99,1599.00 667.84,1598.13"/>
    </edge>
    <edge id=":496_0" function="internal">
        <lane id=":496_0_0" index="0" speed="3.65" length="4.67" shape="850.06,994.32 851.42,993.83 852.30,993.98 852.71,994.78 852.64,996.22"/>
    </edge>
    <edge id=":500_0" function="internal">
        <lane id=":500_0_0" index="0" speed="3.65" length="4.67" shape="730.28,1315.79 729.66,1317.09 728.93,1317.60 728.08,1317.32 727.12,1316.25"/>
    </edge>
    <edge id=":506_0" function="internal">
        <lane id=":506_0_0" index="0" speed="3.65" length="4.67" shape="631.07,1064.78 631.10,1063.34 631.57,1062.58 632.46,1062.49 633.77,1063.08"/>
    </edge>
    <edge id=":508_0" function="internal">
        <lane id=":508_0_0" index="0" speed="3.65" length="4.67" shape="835.55,1183.99 836.76,1184.78 837.17,1185.57 836.78,1186.38 835.59,1187.19"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" speed="7.00" length="11.27" shape="498.79,455.61 496.33,455.05 494.15,455.78 492.26,457.80 490.66,461.12"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" speed="13.89" length="23.79" shape="498.79,455.61 492.74,453.22 487.53,452.13 482.14,451.91 475.57,452.15"/>
        <lane id=":6_1_1" index="1" speed="13.89" length="25.30" shape="500.14,452.71 493.85,450.28 488.13,449.08 482.22,448.75 475.42,448.96"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" speed="13.89" length="30.74" shape="500.14,452.71 493.34,449.09 486.80,444.64 480.90,439.43 476.00,433.57"/>
        <lane id=":6_3_1" index="1" speed="13.89" length="30.74" shape="500.14,452.71 493.75,448.81 488.12,443.73 483.12,437.90 478.63,431.75"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" speed="12.27" length="5.78" shape="500.14,452.71 495.54,449.20"/>
    </edge>
    <edge id=":6_26" function="internal">
        <lane id=":6_26_0" index="0" speed="12.27" length="22.50" shape="495.54,449.20 492.81,443.82 491.95,436.58 492.96,427.46"/>
    </edge>
    <edge id=":6_6" function="internal">
        <lane id=":6_6_0" index="0" speed="10.33" length="19.81" shape="499.24,428.67 498.37,435.51 498.68,440.83 500.17,444.63 502.84,446.90"/>
    </edge>
    <edge id=":6_7" function="internal">
        <lane id=":6_7_0" index="0" speed="13.89" length="33.33" shape="499.24,428.67 497.59,436.57 495.54,445.06 493.19,453.47 490.66,461.12"/>
        <lane id=":6_7_1" index="1" speed="13.89" length="33.33" shape="496.10,428.07 494.47,435.88 492.47,444.20 490.17,452.44 487.65,460.01"/>
    </edge>
    <edge id=":6_9" function="internal">
        <lane id=":6_9_0" index="0" speed="12.98" length="7.35" shape="496.10,428.07 493.92,435.09"/>
    </edge>
    <edge id=":6_10" function="internal">
        <lane id=":6_10_0" index="0" speed="8.16" length="3.14" shape="496.10,428.07 494.77,430.91"/>
    </edge>
    <edge id=":6_27" function="internal">
        <lane id=":6_27_0" index="0" speed="12.98" length="24.64" shape="493.92,435.09 493.35,436.92 488.99,443.35 483.02,447.36 475.42,448.96"/>
    </edge>
    <edge id=":6_28" function="internal">
        <lane id=":6_28_0" index="0" speed="8.16" length="20.41" shape="494.77,430.91 493.37,433.90 488.78,436.62 483.48,435.98 478.63,431.75"/>
    </edge>
    <edge id=":6_11" function="internal">
        <lane id=":6_11_0" index="0" speed="5.48" length="9.71" shape="483.90,428.10 485.93,430.43 487.60,431.00 488.89,429.81 489.82,426.86"/>
    </edge>
    <edge id=":6_12" function="internal">
        <lane id=":6_12_0" index="0" speed="13.89" length="27.88" shape="483.90,428.10 487.98,433.92 492.10,439.01 496.85,443.34 502.84,446.90"/>
        <lane id=":6_12_1" index="1" speed="13.89" length="27.88" shape="481.26,429.92 485.55,435.91 490.11,441.37 495.30,446.08 501.49,449.81"/>
    </edge>
    <edge id=":6_14" function="internal">
        <lane id=":6_14_0" index="0" speed="13.89" length="6.76" shape="481.26,429.92 484.66,435.77"/>
    </edge>
    <edge id=":6_15" function="internal">
        <lane id=":6_15_0" index="0" speed="8.92" length="4.09" shape="481.26,429.92 483.06,433.60"/>
    </edge>
    <edge id=":6_29" function="internal">
        <lane id=":6_29_0" index="0" speed="13.89" length="25.19" shape="484.66,435.77 485.94,437.99 488.57,445.69 489.14,453.03 487.65,460.01"/>
    </edge>
    <edge id=":6_30" function="internal">
        <lane id=":6_30_0" index="0" speed="8.92" length="21.44" shape="483.06,433.60 484.56,436.66 484.85,442.66 481.88,447.05 475.42,448.96"/>
    </edge>
    <edge id=":6_16" function="internal">
        <lane id=":6_16_0" index="0" speed="6.30" length="11.97" shape="475.13,442.56 477.76,441.88 478.79,440.16 478.20,437.38 476.00,433.57"/>
    </edge>
    <edge id=":6_17" function="internal">
        <lane id=":6_17_0" index="0" speed="11.15" length="23.37" shape="475.13,442.56 480.46,441.38 484.68,438.37 487.80,433.52 489.82,426.86"/>
    </edge>
    <edge id=":6_18" function="internal">
        <lane id=":6_18_0" index="0" speed="13.89" length="27.57" shape="475.13,442.56 482.40,442.45 489.33,442.98 496.09,444.38 502.84,446.90"/>
        <lane id=":6_18_1" index="1" speed="13.89" length="27.57" shape="475.28,445.76 482.31,445.60 488.73,446.03 494.97,447.33 501.49,449.81"/>
    </edge>
    <edge id=":6_20" function="internal">
        <lane id=":6_20_0" index="0" speed="9.08" length="24.28" shape="475.28,445.76 482.78,446.34 487.35,448.91 488.97,453.46 487.65,460.01"/>
    </edge>
    <edge id=":6_21" function="internal">
        <lane id=":6_21_0" index="0" speed="6.19" length="10.55" shape="481.65,457.79 482.11,455.18 481.24,453.37 479.07,452.36 475.57,452.15"/>
    </edge>
    <edge id=":6_22" function="internal">
        <lane id=":6_22_0" index="0" speed="13.89" length="25.82" shape="481.65,457.79 482.75,452.35 482.17,446.50 479.93,440.24 476.00,433.57"/>
    </edge>
    <edge id=":6_23" function="internal">
        <lane id=":6_23_0" index="0" speed="13.89" length="32.28" shape="481.65,457.79 484.12,450.38 486.32,442.49 488.23,434.51 489.82,426.86"/>
        <lane id=":6_23_1" index="1" speed="13.89" length="32.28" shape="484.65,458.90 487.15,451.41 489.40,443.34 491.35,435.20 492.96,427.46"/>
    </edge>
    <edge id=":6_25" function="internal">
        <lane id=":6_25_0" index="0" speed="9.60" length="4.71" shape="484.65,458.90 486.79,454.70"/>
    </edge>
    <edge id=":6_31" function="internal">
        <lane id=":6_31_0" index="0" speed="9.60" length="17.46" shape="486.79,454.70 487.71,452.91 491.53,449.40 496.12,448.37 501.49,449.81"/>
    </edge>
    <edge id=":61_0" function="internal">
        <lane id=":61_0_0" index="0" speed="5.93" length="9.28" shape="398.41,321.49 396.61,319.56 394.79,318.94 392.94,319.63 391.07,321.63"/>
    </edge>
    <edge id=":61_1" function="internal">
        <lane id=":61_1_0" index="0" speed="13.89" length="23.24" shape="398.41,321.49 394.62,316.47 391.09,313.26 386.82,311.12 380.77,309.35"/>
        <lane id=":61_1_1" index="1" speed="13.89" length="23.24" shape="401.04,319.67 396.96,314.45 392.80,310.79 387.89,308.22 381.56,306.25"/>
    </edge>
    <edge id=":61_3" function="internal">
        <lane id=":61_3_0" index="0" speed="9.38" length="3.60" shape="401.04,319.67 399.38,316.48"/>
    </edge>
    <edge id=":61_16" function="internal">
        <lane id=":61_16_0" index="0" speed="9.38" length="18.21" shape="399.38,316.48 398.05,313.92 397.56,308.95 399.59,304.76 404.13,301.35"/>
    </edge>
    <edge id=":61_4" function="internal">
        <lane id=":61_4_0" index="0" speed="6.70" length="10.55" shape="407.09,307.02 405.11,308.59 404.32,310.62 404.72,313.10 406.31,316.03"/>
    </edge>
    <edge id=":61_5" function="internal">
        <lane id=":61_5_0" index="0" speed="13.89" length="22.74" shape="407.09,307.02 401.66,310.11 397.93,313.00 394.77,316.56 391.07,321.63"/>
        <lane id=":61_5_1" index="1" speed="13.89" length="22.74" shape="405.61,304.19 400.00,307.43 395.88,310.66 392.34,314.55 388.46,319.78"/>
    </edge>
    <edge id=":61_7" function="internal">
        <lane id=":61_7_0" index="0" speed="13.89" length="5.53" shape="405.61,304.19 400.53,306.35"/>
    </edge>
    <edge id=":61_17" function="internal">
        <lane id=":61_17_0" index="0" speed="13.89" length="19.31" shape="400.53,306.35 399.47,306.80 393.89,307.87 388.16,307.61 381.56,306.25"/>
    </edge>
    <edge id=":61_8" function="internal">
        <lane id=":61_8_0" index="0" speed="13.89" length="20.35" shape="383.13,300.04 388.96,301.45 393.19,301.87 397.27,301.00 402.65,298.51"/>
    </edge>
    <edge id=":61_9" function="internal">
        <lane id=":61_9_0" index="0" speed="13.89" length="27.66" shape="383.13,300.04 390.04,302.42 396.22,305.87 401.65,310.41 406.31,316.03"/>
        <lane id=":61_9_1" index="1" speed="13.89" length="27.66" shape="382.34,303.14 388.96,305.32 394.51,308.33 399.30,312.43 403.67,317.85"/>
    </edge>
    <edge id=":61_11" function="internal">
        <lane id=":61_11_0" index="0" speed="8.85" length="6.57" shape="382.34,303.14 388.43,305.63"/>
    </edge>
    <edge id=":61_18" function="internal">
        <lane id=":61_18_0" index="0" speed="8.85" length="16.01" shape="388.43,305.63 391.47,309.23 391.48,313.94 388.46,319.78"/>
    </edge>
    <edge id=":61_12" function="internal">
        <lane id=":61_12_0" index="0" speed="5.85" length="9.12" shape="383.24,316.07 384.47,313.71 384.46,311.81 383.23,310.35 380.77,309.35"/>
    </edge>
    <edge id=":61_13" function="internal">
        <lane id=":61_13_0" index="0" speed="13.89" length="25.71" shape="383.24,316.07 387.47,310.54 391.79,305.97 396.69,302.06 402.65,298.51"/>
        <lane id=":61_13_1" index="1" speed="13.89" length="25.71" shape="385.85,317.92 389.90,312.54 393.84,308.31 398.35,304.74 404.13,301.35"/>
    </edge>
    <edge id=":61_15" function="internal">
        <lane id=":61_15_0" index="0" speed="8.90" length="6.01" shape="385.85,317.92 389.97,313.55"/>
    </edge>
    <edge id=":61_19" function="internal">
        <lane id=":61_19_0" index="0" speed="8.90" length="16.50" shape="389.97,313.55 390.36,313.14 394.83,311.53 399.27,313.10 403.67,317.85"/>
    </edge>
    <edge id=":613_0" function="internal">
        <lane id=":613_0_0" index="0" speed="3.65" length="4.67" shape="192.93,759.13 191.51,759.36 190.67,759.05 190.42,758.19 190.75,756.79"/>
    </edge>
    <edge id=":645_0" function="internal">
        <lane id=":645_0_0" index="0" speed="3.65" length="4.67" shape="58.90,576.53 58.12,575.31 58.07,574.42 58.76,573.85 60.18,573.59"/>
    </edge>
    <edge id=":65_0" function="internal">
        <lane id=":65_0_0" index="0" speed="8.24" length="15.93" shape="843.80,297.74 841.23,297.43 838.66,299.02 836.09,302.52 833.52,307.92"/>
    </edge>
    <edge id=":65_1" function="internal">
        <lane id=":65_1_0" index="0" speed="13.89" length="24.16" shape="843.80,297.74 839.38,296.43 834.00,296.37 827.65,297.55 820.33,299.98"/>
        <lane id=":65_1_1" index="1" speed="13.89" length="26.80" shape="845.21,294.86 840.16,293.32 834.13,293.16 827.14,294.38 819.17,297.00"/>
    </edge>
    <edge id=":65_3" function="internal">
        <lane id=":65_3_0" index="0" speed="13.89" length="32.08" shape="816.84,291.04 826.11,288.05 834.40,286.74 841.70,287.09 848.03,289.12"/>
        <lane id=":65_3_1" index="1" speed="13.89" length="29.44" shape="818.00,294.02 826.62,291.22 834.27,289.95 840.93,290.21 846.62,291.99"/>
    </edge>
    <edge id=":65_5" function="internal">
        <lane id=":65_5_0" index="0" speed="8.18" length="3.82" shape="818.00,294.02 821.79,293.52"/>
    </edge>
    <edge id=":65_8" function="internal">
        <lane id=":65_8_0" index="0" speed="8.18" length="19.69" shape="821.79,293.52 824.39,293.18 829.14,295.57 831.46,300.35 830.55,306.72"/>
    </edge>
    <edge id=":65_6" function="internal">
        <lane id=":65_6_0" index="0" speed="5.49" length="9.66" shape="824.62,304.32 825.44,301.37 825.00,299.66 823.30,299.20 820.33,299.98"/>
    </edge>
    <edge id=":65_7" function="internal">
        <lane id=":65_7_0" index="0" speed="10.50" length="26.55" shape="827.59,305.52 831.67,297.52 836.21,292.60 841.19,290.76 846.62,291.99"/>
    </edge>
    <edge id=":68_0" function="internal">
        <lane id=":68_0_0" index="0" speed="13.89" length="18.07" shape="1175.60,713.27 1171.56,716.51 1169.06,719.04 1166.94,721.94 1164.07,726.29"/>
        <lane id=":68_0_1" index="1" speed="13.89" length="18.07" shape="1173.67,710.72 1169.38,714.16 1166.71,716.84 1164.46,719.90 1161.41,724.51"/>
    </edge>
    <edge id=":68_2" function="internal">
        <lane id=":68_2_0" index="0" speed="11.24" length="3.93" shape="1173.67,710.72 1170.20,712.58"/>
    </edge>
    <edge id=":68_9" function="internal">
        <lane id=":68_9_0" index="0" speed="11.24" length="15.14" shape="1170.20,712.58 1169.84,712.77 1165.56,713.44 1160.81,712.73 1155.61,710.64"/>
    </edge>
    <edge id=":68_3" function="internal">
        <lane id=":68_3_0" index="0" speed="8.96" length="11.88" shape="1158.52,704.94 1161.96,706.38 1164.98,706.97 1167.59,706.72 1169.79,705.63"/>
        <lane id=":68_3_1" index="1" speed="10.16" length="15.48" shape="1157.07,707.79 1161.39,709.55 1165.27,710.21 1168.72,709.75 1171.73,708.18"/>
    </edge>
    <edge id=":68_5" function="internal">
        <lane id=":68_5_0" index="0" speed="9.09" length="20.27" shape="1157.07,707.79 1161.68,711.05 1163.94,714.93 1163.85,719.41 1161.41,724.51"/>
    </edge>
    <edge id=":68_6" function="internal">
        <lane id=":68_6_0" index="0" speed="6.27" length="9.04" shape="1156.10,720.95 1157.18,718.67 1157.22,716.67 1156.21,714.94 1154.16,713.49"/>
    </edge>
    <edge id=":68_7" function="internal">
        <lane id=":68_7_0" index="0" speed="13.89" length="20.19" shape="1156.10,720.95 1159.46,715.90 1162.04,712.44 1165.08,709.41 1169.79,705.63"/>
        <lane id=":68_7_1" index="1" speed="13.89" length="20.19" shape="1158.75,722.73 1161.98,717.87 1164.36,714.63 1167.19,711.80 1171.73,708.18"/>
    </edge>
    <edge id=":70_0" function="internal">
        <lane id=":70_0_0" index="0" speed="13.89" length="33.59" shape="1094.57,830.20 1088.57,837.45 1081.86,842.31 1074.46,844.77 1066.36,844.83"/>
        <lane id=":70_0_1" index="1" speed="13.89" length="30.01" shape="1091.91,828.42 1086.51,834.96 1080.53,839.35 1073.95,841.58 1066.78,841.66"/>
    </edge>
    <edge id=":70_2" function="internal">
        <lane id=":70_2_0" index="0" speed="8.31" length="5.48" shape="1091.91,828.42 1087.92,832.19"/>
    </edge>
    <edge id=":70_8" function="internal">
        <lane id=":70_8_0" index="0" speed="8.31" length="17.82" shape="1087.92,832.19 1087.23,832.84 1082.10,833.81 1077.45,831.45 1074.20,825.89"/>
    </edge>
    <edge id=":70_3" function="internal">
        <lane id=":70_3_0" index="0" speed="5.53" length="9.46" shape="1080.30,823.97 1081.52,826.64 1082.98,827.69 1084.67,827.09 1086.59,824.86"/>
    </edge>
    <edge id=":70_4" function="internal">
        <lane id=":70_4_0" index="0" speed="9.23" length="25.69" shape="1077.25,824.93 1078.84,833.07 1077.62,838.58 1073.60,841.44 1066.78,841.66"/>
    </edge>
    <edge id=":70_5" function="internal">
        <lane id=":70_5_0" index="0" speed="6.40" length="11.62" shape="1067.63,835.32 1070.27,835.11 1071.74,833.63 1072.03,830.88 1071.15,826.85"/>
    </edge>
    <edge id=":70_6" function="internal">
        <lane id=":70_6_0" index="0" speed="12.32" length="22.86" shape="1067.63,835.32 1072.93,835.21 1077.86,833.44 1082.41,829.99 1086.59,824.86"/>
        <lane id=":70_6_1" index="1" speed="13.23" length="26.44" shape="1067.21,838.49 1073.44,838.40 1079.20,836.39 1084.46,832.48 1089.25,826.64"/>
    </edge>
    <edge id=":76_0" function="internal">
        <lane id=":76_0_0" index="0" speed="6.57" length="9.09" shape="328.91,926.10 326.80,924.75 324.77,924.37 322.81,924.98 320.92,926.56"/>
        <lane id=":76_0_1" index="1" speed="8.05" length="14.17" shape="330.99,923.67 327.71,921.57 324.54,921.00 321.48,921.95 318.53,924.43"/>
    </edge>
    <edge id=":76_2" function="internal">
        <lane id=":76_2_0" index="0" speed="9.26" length="19.30" shape="330.99,923.67 327.51,919.69 326.12,915.56 326.84,911.25 329.66,906.78"/>
    </edge>
    <edge id=":76_3" function="internal">
        <lane id=":76_3_0" index="0" speed="6.51" length="9.01" shape="334.54,910.93 333.22,913.01 332.89,915.02 333.53,916.95 335.16,918.81"/>
    </edge>
    <edge id=":76_4" function="internal">
        <lane id=":76_4_0" index="0" speed="13.89" length="20.69" shape="334.54,910.93 320.92,926.56"/>
        <lane id=":76_4_1" index="1" speed="13.89" length="20.69" shape="332.10,908.85 318.53,924.43"/>
    </edge>
    <edge id=":76_6" function="internal">
        <lane id=":76_6_0" index="0" speed="13.89" length="20.54" shape="313.76,920.17 327.23,904.71"/>
        <lane id=":76_6_1" index="1" speed="13.89" length="20.54" shape="316.15,922.30 329.66,906.78"/>
    </edge>
    <edge id=":76_8" function="internal">
        <lane id=":76_8_0" index="0" speed="9.30" length="4.62" shape="316.15,922.30 319.68,919.33"/>
    </edge>
    <edge id=":76_9" function="internal">
        <lane id=":76_9_0" index="0" speed="9.30" length="14.65" shape="319.68,919.33 320.16,918.92 324.32,917.62 328.62,918.39 333.08,921.24"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" speed="5.73" length="9.19" shape="780.57,435.78 779.72,433.19 778.36,431.91 776.49,431.95 774.12,433.29"/>
    </edge>
    <edge id=":8_1" function="internal">
        <lane id=":8_1_0" index="0" speed="13.89" length="21.89" shape="780.57,435.78 779.25,429.45 778.40,424.43 778.60,419.51 780.41,413.50"/>
        <lane id=":8_1_1" index="1" speed="13.89" length="21.89" shape="783.72,435.19 782.37,429.15 781.46,424.74 781.59,420.43 783.38,414.70"/>
    </edge>
    <edge id=":8_3" function="internal">
        <lane id=":8_3_0" index="0" speed="13.89" length="17.40" shape="789.31,417.10 787.86,421.89 787.89,425.38 788.80,428.97 790.01,434.03"/>
    </edge>
    <edge id=":8_4" function="internal">
        <lane id=":8_4_0" index="0" speed="13.89" length="21.81" shape="789.31,417.10 786.47,422.69 783.29,426.40 779.32,429.51 774.12,433.29"/>
        <lane id=":8_4_1" index="1" speed="13.89" length="21.81" shape="786.35,415.90 783.67,421.28 780.84,424.53 777.22,427.17 772.18,430.75"/>
    </edge>
    <edge id=":8_6" function="internal">
        <lane id=":8_6_0" index="0" speed="13.89" length="18.43" shape="768.30,425.66 772.62,422.68 775.71,420.61 778.12,418.02 780.41,413.50"/>
        <lane id=":8_6_1" index="1" speed="13.89" length="18.43" shape="770.24,428.20 774.95,424.91 778.29,422.58 780.89,419.69 783.38,414.70"/>
    </edge>
    <edge id=":8_8" function="internal">
        <lane id=":8_8_0" index="0" speed="8.81" length="6.82" shape="770.24,428.20 776.17,424.84"/>
    </edge>
    <edge id=":8_9" function="internal">
        <lane id=":8_9_0" index="0" speed="8.81" length="16.85" shape="776.17,424.84 776.35,424.74 781.15,424.65 784.66,427.94 786.86,434.61"/>
    </edge>
    <edge id=":82_0" function="internal">
        <lane id=":82_0_0" index="0" speed="13.89" length="17.47" shape="485.63,1063.84 483.62,1059.41 481.58,1056.73 478.91,1054.49 475.05,1051.37"/>
        <lane id=":82_0_1" index="1" speed="13.89" length="17.47" shape="488.62,1062.70 486.43,1057.84 484.23,1054.87 481.35,1052.37 477.14,1048.94"/>
    </edge>
    <edge id=":82_2" function="internal">
        <lane id=":82_2_0" index="0" speed="13.89" length="4.90" shape="488.62,1062.70 487.29,1057.98"/>
    </edge>
    <edge id=":82_9" function="internal">
        <lane id=":82_9_0" index="0" speed="13.89" length="15.13" shape="487.29,1057.98 487.07,1057.19 487.27,1053.15 488.84,1049.15 491.39,1043.75"/>
    </edge>
    <edge id=":82_3" function="internal">
        <lane id=":82_3_0" index="0" speed="12.79" length="15.00" shape="497.24,1046.34 495.25,1050.36 493.88,1053.33 493.53,1056.32 494.60,1060.42"/>
        <lane id=":82_3_1" index="1" speed="13.79" length="17.51" shape="494.31,1045.05 492.04,1049.75 490.57,1053.24 490.30,1056.76 491.61,1061.56"/>
    </edge>
    <edge id=":82_5" function="internal">
        <lane id=":82_5_0" index="0" speed="8.90" length="21.80" shape="494.31,1045.05 491.00,1050.35 487.03,1052.77 482.41,1052.30 477.14,1048.94"/>
    </edge>
    <edge id=":82_6" function="internal">
        <lane id=":82_6_0" index="0" speed="5.97" length="9.09" shape="481.30,1044.08 483.50,1045.48 485.43,1045.68 487.08,1044.67 488.46,1042.46"/>
    </edge>
    <edge id=":82_7" function="internal">
        <lane id=":82_7_0" index="0" speed="13.89" length="20.66" shape="481.30,1044.08 486.08,1048.06 489.46,1051.19 492.09,1054.84 494.60,1060.42"/>
        <lane id=":82_7_1" index="1" speed="13.89" length="20.66" shape="479.22,1046.51 483.79,1050.26 486.89,1053.00 489.25,1056.26 491.61,1061.56"/>
    </edge>
    <edge id=":91_0" function="internal">
        <lane id=":91_0_0" index="0" speed="13.89" length="35.17" shape="653.49,365.20 644.20,367.59 635.82,367.11 628.36,363.79 621.81,357.60"/>
        <lane id=":91_0_1" index="1" speed="13.20" length="31.07" shape="652.33,362.22 644.09,364.35 636.67,363.95 630.07,361.04 624.31,355.61"/>
    </edge>
    <edge id=":91_2" function="internal">
        <lane id=":91_2_0" index="0" speed="8.30" length="6.22" shape="652.33,362.22 646.18,363.14"/>
    </edge>
    <edge id=":91_8" function="internal">
        <lane id=":91_8_0" index="0" speed="8.30" length="17.10" shape="646.18,363.14 645.96,363.17 641.20,361.01 638.75,356.41 639.28,349.99"/>
    </edge>
    <edge id=":91_3" function="internal">
        <lane id=":91_3_0" index="0" speed="5.53" length="9.47" shape="645.38,351.93 644.83,354.83 645.42,356.52 647.14,356.99 650.00,356.26"/>
    </edge>
    <edge id=":91_4" function="internal">
        <lane id=":91_4_0" index="0" speed="8.60" length="23.97" shape="642.33,350.96 639.10,356.98 634.57,360.00 629.41,359.67 624.31,355.61"/>
    </edge>
    <edge id=":91_5" function="internal">
        <lane id=":91_5_0" index="0" speed="5.86" length="10.32" shape="629.31,351.61 631.38,353.49 633.22,353.69 634.84,352.20 636.23,349.02"/>
    </edge>
    <edge id=":91_6" function="internal">
        <lane id=":91_6_0" index="0" speed="11.38" length="22.89" shape="629.31,351.61 633.51,355.54 638.36,357.62 643.86,357.86 650.00,356.26"/>
        <lane id=":91_6_1" index="1" speed="12.32" length="26.98" shape="626.81,353.61 631.79,358.29 637.51,360.79 643.97,361.10 651.16,359.24"/>
    </edge>
    <edge id=":97_0" function="internal">
        <lane id=":97_0_0" index="0" speed="5.86" length="9.64" shape="495.16,156.29 493.75,153.64 492.10,152.45 490.23,152.70 488.12,154.41"/>
    </edge>
    <edge id=":97_1" function="internal">
        <lane id=":97_1_0" index="0" speed="13.89" length="23.07" shape="495.16,156.29 487.19,134.57"/>
        <lane id=":97_1_1" index="1" speed="13.89" length="23.07" shape="498.15,155.14 490.23,133.56"/>
    </edge>
    <edge id=":97_3" function="internal">
        <lane id=":97_3_0" index="0" speed="8.81" length="6.05" shape="498.15,155.14 496.74,149.26"/>
    </edge>
    <edge id=":97_16" function="internal">
        <lane id=":97_16_0" index="0" speed="8.81" length="18.23" shape="496.74,149.26 496.45,148.06 497.75,143.38 502.04,141.10 509.32,141.22"/>
    </edge>
    <edge id=":97_4" function="internal">
        <lane id=":97_4_0" index="0" speed="5.68" length="9.23" shape="508.37,147.55 505.60,147.50 503.97,148.37 503.48,150.15 504.12,152.84"/>
    </edge>
    <edge id=":97_5" function="internal">
        <lane id=":97_5_0" index="0" speed="13.23" length="22.30" shape="508.37,147.55 502.49,147.28 497.16,148.34 492.37,150.71 488.12,154.41"/>
        <lane id=":97_5_1" index="1" speed="13.89" length="25.44" shape="508.85,144.38 502.16,144.09 496.08,145.30 490.61,148.02 485.76,152.25"/>
    </edge>
    <edge id=":97_7" function="internal">
        <lane id=":97_7_0" index="0" speed="12.35" length="4.03" shape="508.85,144.38 504.92,143.51"/>
    </edge>
    <edge id=":97_17" function="internal">
        <lane id=":97_17_0" index="0" speed="12.35" length="18.54" shape="504.92,143.51 501.76,142.81 496.29,140.49 492.45,137.40 490.23,133.56"/>
    </edge>
    <edge id=":97_8" function="internal">
        <lane id=":97_8_0" index="0" speed="10.33" length="15.58" shape="496.30,131.54 497.73,133.71 500.46,135.53 504.48,136.97 509.80,138.05"/>
    </edge>
    <edge id=":97_9" function="internal">
        <lane id=":97_9_0" index="0" speed="13.89" length="22.77" shape="496.30,131.54 504.12,152.84"/>
        <lane id=":97_9_1" index="1" speed="13.89" length="22.77" shape="493.26,132.55 501.14,153.99"/>
    </edge>
    <edge id=":97_11" function="internal">
        <lane id=":97_11_0" index="0" speed="12.49" length="3.30" shape="493.26,132.55 493.70,135.82"/>
    </edge>
    <edge id=":97_18" function="internal">
        <lane id=":97_18_0" index="0" speed="12.49" length="18.74" shape="493.70,135.82 493.84,136.93 492.79,141.68 490.09,146.78 485.76,152.25"/>
    </edge>
    <edge id=":97_12" function="internal">
        <lane id=":97_12_0" index="0" speed="10.47" length="15.29" shape="481.03,147.94 484.33,143.91 486.46,140.34 487.41,137.22 487.19,134.57"/>
    </edge>
    <edge id=":97_13" function="internal">
        <lane id=":97_13_0" index="0" speed="13.89" length="31.73" shape="481.03,147.94 487.10,142.64 493.92,139.22 501.49,137.69 509.80,138.05"/>
        <lane id=":97_13_1" index="1" speed="13.89" length="28.58" shape="483.39,150.10 488.86,145.33 495.00,142.26 501.82,140.89 509.32,141.22"/>
    </edge>
    <edge id=":97_15" function="internal">
        <lane id=":97_15_0" index="0" speed="8.89" length="8.20" shape="483.39,150.10 488.78,145.65 489.97,145.44"/>
    </edge>
    <edge id=":97_19" function="internal">
        <lane id=":97_19_0" index="0" speed="8.89" length="15.87" shape="489.97,145.44 493.54,144.81 497.66,147.59 501.14,153.99"/>
    </edge>

    <edge id="-10" from="8" to="2" priority="-1">
        <lane id="-10_0" index="0" speed="13.89" length="151.02" shape="790.01,434.03 817.60,582.50"/>
        <lane id="-10_1" index="1" speed="13.89" length="151.02" shape="786.86,434.61 814.46,583.09"/>
    </edge>
    <edge id="-101" from="91" to="65" priority="-1">
        <lane id="-101_0" index="0" speed="13.89" length="179.13" shape="650.00,356.26 816.84,291.04"/>
        <lane id="-101_1" index="1" speed="13.89" length="179.13" shape="651.16,359.24 818.00,294.02"/>
    </edge>
    <edge id="-107" from="106" to="65" priority="-1">
        <lane id="-107_0" index="0" speed="13.89" length="215.72" shape="1037.49,392.71 843.80,297.74"/>
        <lane id="-107_1" index="1" speed="13.89" length="215.72" shape="1038.90,389.84 845.21,294.86"/>
    </edge>
    <edge id="-109" from="108" to="11" priority="-1">
        <lane id="-109_0" index="0" speed="13.89" length="111.94" shape="896.44,817.15 846.29,717.08"/>
        <lane id="-109_1" index="1" speed="13.89" length="111.94" shape="899.30,815.72 849.15,715.65"/>
    </edge>
    <edge id="-12" from="11" to="2" priority="-1">
        <lane id="-12_0" index="0" speed="13.89" length="84.74" shape="837.56,696.39 815.07,614.69"/>
        <lane id="-12_1" index="1" speed="13.89" length="84.74" shape="840.65,695.54 818.16,613.84"/>
    </edge>
    <edge id="-129" from="128" to="11" priority="-1">
        <lane id="-129_0" index="0" speed="13.89" length="211.79" shape="707.25,882.28 831.65,710.88"/>
        <lane id="-129_1" index="1" speed="13.89" length="211.79" shape="709.84,884.16 834.24,712.76"/>
    </edge>
    <edge id="-130" from="70" to="68" priority="-1">
        <lane id="-130_0" index="0" speed="13.89" length="125.02" shape="1086.59,824.86 1156.10,720.95"/>
        <lane id="-130_1" index="1" speed="13.89" length="125.02" shape="1089.25,826.64 1158.75,722.73"/>
    </edge>
    <edge id="-132" from="131" to="68" priority="-1">
        <lane id="-132_0" index="0" speed="13.89" length="173.67" shape="1313.83,608.12 1175.60,713.27"/>
        <lane id="-132_1" index="1" speed="13.89" length="173.67" shape="1311.89,605.58 1173.67,710.72"/>
    </edge>
    <edge id="-133" from="108" to="70" priority="-1">
        <lane id="-133_0" index="0" speed="13.89" length="162.83" shape="906.24,813.72 1067.63,835.32"/>
        <lane id="-133_1" index="1" speed="13.89" length="162.83" shape="905.82,816.89 1067.21,838.49"/>
    </edge>
    <edge id="-134" from="82" to="76" priority="-1">
        <lane id="-134_0" index="0" speed="13.89" length="192.48" shape="475.05,1051.37 328.91,926.10"/>
        <lane id="-134_1" index="1" speed="13.89" length="192.48" shape="477.14,1048.94 330.99,923.67"/>
    </edge>
    <edge id="-136" from="135" to="76" priority="-1">
        <lane id="-136_0" index="0" speed="13.89" length="121.82" shape="232.66,1011.07 313.76,920.17"/>
        <lane id="-136_1" index="1" speed="13.89" length="121.82" shape="235.05,1013.20 316.15,922.30"/>
    </edge>
    <edge id="-140" from="139" to="82" priority="-1">
        <lane id="-140_0" index="0" speed="13.89" length="206.21" shape="559.03,1256.54 485.63,1063.84"/>
        <lane id="-140_1" index="1" speed="13.89" length="206.21" shape="562.02,1255.40 488.62,1062.70"/>
    </edge>
    <edge id="-16" from="15" to="2" priority="-1">
        <lane id="-16_0" index="0" speed="13.89" length="182.13" shape="1007.97,641.03 829.04,607.04"/>
        <lane id="-16_1" index="1" speed="13.89" length="182.13" shape="1008.56,637.88 829.63,603.90"/>
    </edge>
    <edge id="-18" from="17" to="4" priority="-1">
        <lane id="-18_0" index="0" speed="13.89" length="135.48" shape="448.68,778.61 578.34,739.32"/>
        <lane id="-18_1" index="1" speed="13.89" length="135.48" shape="449.61,781.67 579.27,742.38"/>
    </edge>
    <edge id="-20" from="19" to="4" priority="-1">
        <lane id="-20_0" index="0" speed="13.89" length="104.67" shape="567.65,856.10 586.28,753.10"/>
        <lane id="-20_1" index="1" speed="13.89" length="104.67" shape="570.79,856.67 589.43,753.67"/>
    </edge>
    <edge id="-214" from="213" to="91" priority="-1">
        <lane id="-214_0" index="0" speed="13.89" length="175.87" shape="698.64,184.32 645.38,351.93"/>
        <lane id="-214_1" index="1" speed="13.89" length="175.87" shape="695.59,183.35 642.33,350.96"/>
    </edge>
    <edge id="-216" from="215" to="97" priority="-1">
        <lane id="-216_0" index="0" speed="13.89" length="179.16" shape="360.28,280.29 481.03,147.94"/>
        <lane id="-216_1" index="1" speed="13.89" length="179.16" shape="362.65,282.45 483.39,150.10"/>
    </edge>
    <edge id="-217" from="213" to="97" priority="-1">
        <lane id="-217_0" index="0" speed="13.89" length="176.41" shape="682.82,173.77 508.37,147.55"/>
        <lane id="-217_1" index="1" speed="13.89" length="176.41" shape="683.30,170.60 508.85,144.38"/>
    </edge>
    <edge id="-22" from="21" to="6" priority="-1">
        <lane id="-22_0" index="0" speed="13.89" length="172.74" shape="302.57,450.55 475.13,442.56"/>
        <lane id="-22_1" index="1" speed="13.89" length="172.74" shape="302.72,453.74 475.28,445.76"/>
    </edge>
    <edge id="-223" from="222" to="97" priority="-1">
        <lane id="-223_0" index="0" speed="13.89" length="95.71" shape="466.04,40.74 496.30,131.54"/>
        <lane id="-223_1" index="1" speed="13.89" length="95.71" shape="463.00,41.75 493.26,132.55"/>
    </edge>
    <edge id="-239" from="238" to="61" priority="-1">
        <lane id="-239_0" index="0" speed="13.89" length="139.59" shape="247.81,265.79 383.13,300.04"/>
        <lane id="-239_1" index="1" speed="13.89" length="139.59" shape="247.02,268.89 382.34,303.14"/>
    </edge>
    <edge id="-241" from="240" to="106" priority="-1">
        <lane id="-241_0" index="0" speed="13.89" length="88.82" shape="1076.07,294.19 1058.12,381.17"/>
        <lane id="-241_1" index="1" speed="13.89" length="88.82" shape="1072.94,293.54 1054.98,380.53"/>
    </edge>
    <edge id="-247" from="246" to="106" priority="-1">
        <lane id="-247_0" index="0" speed="13.89" length="86.06" shape="1149.22,376.87 1065.20,395.48"/>
        <lane id="-247_1" index="1" speed="13.89" length="86.06" shape="1148.53,373.74 1064.51,392.36"/>
    </edge>
    <edge id="-251" from="250" to="131" priority="-1">
        <lane id="-251_0" index="0" speed="13.89" length="136.63" shape="1474.33,569.59 1340.21,595.68"/>
        <lane id="-251_1" index="1" speed="13.89" length="136.63" shape="1473.72,566.45 1339.60,592.54"/>
    </edge>
    <edge id="-253" from="252" to="131" priority="-1">
        <lane id="-253_0" index="0" speed="13.89" length="189.08" shape="1266.71,397.57 1324.56,577.58"/>
        <lane id="-253_1" index="1" speed="13.89" length="189.08" shape="1263.66,398.55 1321.51,578.56"/>
    </edge>
    <edge id="-255" from="254" to="131" priority="-1">
        <lane id="-255_0" index="0" speed="13.89" length="211.24" shape="1466.06,770.33 1330.57,608.26"/>
        <lane id="-255_1" index="1" speed="13.89" length="211.24" shape="1468.51,768.28 1333.02,606.21"/>
    </edge>
    <edge id="-277" from="276" to="131" priority="-1">
        <lane id="-277_0" index="0" speed="13.89" length="106.40" shape="1205.80,559.28 1309.05,584.95"/>
        <lane id="-277_1" index="1" speed="13.89" length="106.40" shape="1205.03,562.38 1308.28,588.06"/>
    </edge>
    <edge id="-279" from="278" to="135" priority="-1">
        <lane id="-279_0" index="0" speed="13.89" length="96.09" shape="304.21,1104.56 236.61,1036.26"/>
        <lane id="-279_1" index="1" speed="13.89" length="96.09" shape="306.48,1102.31 238.89,1034.01"/>
    </edge>
    <edge id="-281" from="280" to="135" priority="-1">
        <lane id="-281_0" index="0" speed="13.89" length="221.08" shape="8.15,1110.30 211.80,1024.24"/>
        <lane id="-281_1" index="1" speed="13.89" length="221.08" shape="9.40,1113.25 213.04,1027.18"/>
    </edge>
    <edge id="-283" from="282" to="135" priority="-1">
        <lane id="-283_0" index="0" speed="13.89" length="160.61" shape="102.73,901.57 222.07,1009.07"/>
        <lane id="-283_1" index="1" speed="13.89" length="160.61" shape="100.59,903.95 219.92,1011.45"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" speed="13.89" length="151.57" shape="798.90,596.88 662.04,531.71"/>
        <lane id="-3_1" index="1" speed="13.89" length="151.57" shape="800.27,593.99 663.42,528.82"/>
    </edge>
    <edge id="-30" from="29" to="6" priority="-1">
        <lane id="-30_0" index="0" speed="13.89" length="116.82" shape="441.14,567.36 481.65,457.79"/>
        <lane id="-30_1" index="1" speed="13.89" length="116.82" shape="444.14,568.47 484.65,458.90"/>
    </edge>
    <edge id="-36" from="35" to="6" priority="-1">
        <lane id="-36_0" index="0" speed="13.89" length="176.57" shape="532.67,255.29 499.24,428.67"/>
        <lane id="-36_1" index="1" speed="13.89" length="176.57" shape="529.53,254.69 496.10,428.07"/>
    </edge>
    <edge id="-381" from="380" to="135" priority="-1">
        <lane id="-381_0" index="0" speed="13.89" length="206.44" shape="168.43,1237.06 220.38,1037.27"/>
        <lane id="-381_1" index="1" speed="13.89" length="206.44" shape="171.53,1237.87 223.48,1038.07"/>
    </edge>
    <edge id="-383" from="382" to="139" priority="-1">
        <lane id="-383_0" index="0" speed="13.89" length="215.23" shape="624.66,1482.45 565.45,1275.52"/>
        <lane id="-383_1" index="1" speed="13.89" length="215.23" shape="627.74,1481.57 568.53,1274.64"/>
    </edge>
    <edge id="-389" from="388" to="139" priority="-1">
        <lane id="-389_0" index="0" speed="13.89" length="138.12" shape="700.79,1197.49 579.83,1264.17"/>
        <lane id="-389_1" index="1" speed="13.89" length="138.12" shape="699.25,1194.69 578.28,1261.37"/>
    </edge>
    <edge id="-396" from="395" to="29" priority="-1">
        <lane id="-396_0" index="0" speed="13.89" length="182.61" shape="279.49,468.23 432.14,568.45"/>
        <lane id="-396_1" index="1" speed="13.89" length="182.61" shape="277.74,470.90 430.38,571.13"/>
    </edge>
    <edge id="-416" from="415" to="29" priority="-1">
        <lane id="-416_0" index="0" speed="13.89" length="153.84" shape="292.73,661.97 425.43,584.15"/>
        <lane id="-416_1" index="1" speed="13.89" length="153.84" shape="294.35,664.73 427.05,586.91"/>
    </edge>
    <edge id="-420" from="419" to="213" priority="-1">
        <lane id="-420_0" index="0" speed="13.89" length="160.36" shape="647.55,3.70 697.82,155.97"/>
        <lane id="-420_1" index="1" speed="13.89" length="160.36" shape="644.51,4.71 694.78,156.98"/>
    </edge>
    <edge id="-422" from="421" to="213" priority="-1">
        <lane id="-422_0" index="0" speed="13.89" length="155.20" shape="836.91,264.51 705.61,181.77"/>
        <lane id="-422_1" index="1" speed="13.89" length="155.20" shape="838.62,261.80 707.32,179.06"/>
    </edge>
    <edge id="-429" from="428" to="222" priority="-1">
        <lane id="-429_0" index="0" speed="13.89" length="117.92" shape="345.71,97.32 444.71,33.25"/>
        <lane id="-429_1" index="1" speed="13.89" length="117.92" shape="347.45,100.00 446.45,35.94"/>
    </edge>
    <edge id="-430" from="419" to="222" priority="-1">
        <lane id="-430_0" index="0" speed="13.89" length="169.22" shape="636.65,5.64 469.73,33.47"/>
        <lane id="-430_1" index="1" speed="13.89" length="169.22" shape="636.12,2.48 469.21,30.31"/>
    </edge>
    <edge id="-431" from="395" to="238" priority="-1">
        <lane id="-431_0" index="0" speed="13.89" length="177.23" shape="256.57,456.59 230.69,281.26"/>
        <lane id="-431_1" index="1" speed="13.89" length="177.23" shape="259.73,456.13 233.85,280.79"/>
    </edge>
    <edge id="-432" from="428" to="238" priority="-1">
        <lane id="-432_0" index="0" speed="13.89" length="186.02" shape="350.48,105.81 244.90,258.96"/>
        <lane id="-432_1" index="1" speed="13.89" length="186.02" shape="347.84,104.00 242.26,257.15"/>
    </edge>
    <edge id="-436" from="435" to="238" priority="-1">
        <lane id="-436_0" index="0" speed="13.89" length="181.10" shape="42.61,278.27 223.08,263.16"/>
        <lane id="-436_1" index="1" speed="13.89" length="181.10" shape="42.88,281.46 223.34,266.35"/>
    </edge>
    <edge id="-437" from="246" to="240" priority="-1">
        <lane id="-437_0" index="0" speed="13.89" length="97.57" shape="1148.94,361.14 1078.75,293.36"/>
        <lane id="-437_1" index="1" speed="13.89" length="97.57" shape="1151.16,358.84 1080.97,291.06"/>
    </edge>
    <edge id="-439" from="252" to="246" priority="-1">
        <lane id="-439_0" index="0" speed="13.89" length="83.50" shape="1256.47,399.45 1176.01,377.13"/>
        <lane id="-439_1" index="1" speed="13.89" length="83.50" shape="1257.33,396.37 1176.86,374.05"/>
    </edge>
    <edge id="-440" from="276" to="246" priority="-1">
        <lane id="-440_0" index="0" speed="13.89" length="168.90" shape="1189.78,549.92 1161.36,383.43"/>
        <lane id="-440_1" index="1" speed="13.89" length="168.90" shape="1192.93,549.38 1164.51,382.89"/>
    </edge>
    <edge id="-465" from="464" to="276" priority="-1">
        <lane id="-465_0" index="0" speed="13.89" length="169.60" shape="1017.48,526.50 1184.66,555.04"/>
        <lane id="-465_1" index="1" speed="13.89" length="169.60" shape="1016.94,529.65 1184.12,558.19"/>
    </edge>
    <edge id="-469" from="280" to="380" priority="-1">
        <lane id="-469_0" index="0" speed="13.89" length="190.68" shape="11.53,1121.88 161.74,1239.33"/>
        <lane id="-469_1" index="1" speed="13.89" length="190.68" shape="9.56,1124.40 159.77,1241.85"/>
    </edge>
    <edge id="-471" from="470" to="380" priority="-1">
        <lane id="-471_0" index="0" speed="13.89" length="197.70" shape="365.33,1321.29 177.61,1259.27"/>
        <lane id="-471_1" index="1" speed="13.89" length="197.70" shape="366.34,1318.25 178.61,1256.24"/>
    </edge>
    <edge id="-481" from="480" to="380" priority="-1">
        <lane id="-481_0" index="0" speed="13.89" length="108.71" shape="109.65,1353.42 160.96,1257.59"/>
        <lane id="-481_1" index="1" speed="13.89" length="108.71" shape="112.47,1354.93 163.78,1259.10"/>
    </edge>
    <edge id="-485" from="484" to="382" priority="-1">
        <lane id="-485_0" index="0" speed="13.89" length="168.21" shape="813.53,1503.19 645.44,1496.79"/>
        <lane id="-485_1" index="1" speed="13.89" length="168.21" shape="813.65,1499.99 645.56,1493.59"/>
    </edge>
    <edge id="-487" from="486" to="382" priority="-1">
        <lane id="-487_0" index="0" speed="13.89" length="96.87" shape="526.20,1510.59 620.68,1489.18"/>
        <lane id="-487_1" index="1" speed="13.89" length="96.87" shape="526.91,1513.71 621.38,1492.30"/>
    </edge>
    <edge id="-495" from="494" to="382" priority="-1">
        <lane id="-495_0" index="0" speed="13.89" length="99.03" shape="664.82,1599.18 632.13,1505.71"/>
        <lane id="-495_1" index="1" speed="13.89" length="99.03" shape="667.84,1598.13 635.15,1504.65"/>
    </edge>
    <edge id="-497" from="496" to="388" priority="-1">
        <lane id="-497_0" index="0" speed="13.89" length="221.23" shape="855.21,998.12 723.93,1176.19"/>
        <lane id="-497_1" index="1" speed="13.89" length="221.23" shape="852.64,996.22 721.36,1174.29"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" speed="13.89" length="206.69" shape="590.86,731.17 643.41,531.27"/>
        <lane id="-5_1" index="1" speed="13.89" length="206.69" shape="593.96,731.98 646.50,532.09"/>
    </edge>
    <edge id="-501" from="500" to="388" priority="-1">
        <lane id="-501_0" index="0" speed="13.89" length="117.21" shape="723.95,1316.71 707.22,1200.69"/>
        <lane id="-501_1" index="1" speed="13.89" length="117.21" shape="727.12,1316.25 710.39,1200.24"/>
    </edge>
    <edge id="-507" from="506" to="388" priority="-1">
        <lane id="-507_0" index="0" speed="13.89" length="132.06" shape="636.48,1061.37 707.00,1173.02"/>
        <lane id="-507_1" index="1" speed="13.89" length="132.06" shape="633.77,1063.08 704.29,1174.73"/>
    </edge>
    <edge id="-509" from="508" to="388" priority="-1">
        <lane id="-509_0" index="0" speed="13.89" length="108.66" shape="835.62,1190.39 726.96,1191.52"/>
        <lane id="-509_1" index="1" speed="13.89" length="108.66" shape="835.59,1187.19 726.93,1188.32"/>
    </edge>
    <edge id="-612" from="415" to="395" priority="-1">
        <lane id="-612_0" index="0" speed="13.89" length="179.19" shape="276.84,658.80 259.25,480.47"/>
        <lane id="-612_1" index="1" speed="13.89" length="179.19" shape="280.02,658.48 262.43,480.16"/>
    </edge>
    <edge id="-614" from="613" to="415" priority="-1">
        <lane id="-614_0" index="0" speed="13.89" length="110.80" shape="188.57,754.44 269.74,679.03"/>
        <lane id="-614_1" index="1" speed="13.89" length="110.80" shape="190.75,756.79 271.92,681.37"/>
    </edge>
    <edge id="-62" from="61" to="6" priority="-1">
        <lane id="-62_0" index="0" speed="13.89" length="136.31" shape="406.31,316.03 483.90,428.10"/>
        <lane id="-62_1" index="1" speed="13.89" length="136.31" shape="403.67,317.85 481.26,429.92"/>
    </edge>
    <edge id="-646" from="645" to="415" priority="-1">
        <lane id="-646_0" index="0" speed="13.89" length="229.19" shape="61.47,570.66 271.33,662.79"/>
        <lane id="-646_1" index="1" speed="13.89" length="229.19" shape="60.18,573.59 270.05,665.72"/>
    </edge>
    <edge id="-66" from="65" to="8" priority="-1">
        <lane id="-66_0" index="0" speed="13.89" length="117.79" shape="833.52,307.92 789.31,417.10"/>
        <lane id="-66_1" index="1" speed="13.89" length="117.79" shape="830.55,306.72 786.35,415.90"/>
    </edge>
    <edge id="-69" from="68" to="15" priority="-1">
        <lane id="-69_0" index="0" speed="13.89" length="137.70" shape="1154.16,713.49 1031.54,650.82"/>
        <lane id="-69_1" index="1" speed="13.89" length="137.70" shape="1155.61,710.64 1033.00,647.97"/>
    </edge>
    <edge id="-7" from="6" to="1" priority="-1">
        <lane id="-7_0" index="0" speed="13.89" length="156.33" shape="502.84,446.90 644.58,512.85"/>
        <lane id="-7_1" index="1" speed="13.89" length="156.33" shape="501.49,449.81 643.23,515.76"/>
    </edge>
    <edge id="-71" from="70" to="15" priority="-1">
        <lane id="-71_0" index="0" speed="13.89" length="177.46" shape="1071.15,826.85 1017.77,657.61"/>
        <lane id="-71_1" index="1" speed="13.89" length="177.46" shape="1074.20,825.89 1020.83,656.65"/>
    </edge>
    <edge id="-72" from="19" to="17" priority="-1">
        <lane id="-72_0" index="0" speed="13.89" length="128.19" shape="556.22,867.36 445.85,802.17"/>
        <lane id="-72_1" index="1" speed="13.89" length="128.19" shape="557.85,864.61 447.48,799.41"/>
    </edge>
    <edge id="-73" from="29" to="17" priority="-1">
        <lane id="-73_0" index="0" speed="13.89" length="179.67" shape="445.56,596.28 437.67,775.78"/>
        <lane id="-73_1" index="1" speed="13.89" length="179.67" shape="442.37,596.14 434.47,775.64"/>
    </edge>
    <edge id="-77" from="76" to="17" priority="-1">
        <lane id="-77_0" index="0" speed="13.89" length="147.14" shape="327.23,904.71 422.56,792.63"/>
        <lane id="-77_1" index="1" speed="13.89" length="147.14" shape="329.66,906.78 425.00,794.70"/>
    </edge>
    <edge id="-83" from="82" to="19" priority="-1">
        <lane id="-83_0" index="0" speed="13.89" length="181.07" shape="488.46,1042.46 561.71,876.86"/>
        <lane id="-83_1" index="1" speed="13.89" length="181.07" shape="491.39,1043.75 564.64,878.16"/>
    </edge>
    <edge id="-86" from="61" to="35" priority="-1">
        <lane id="-86_0" index="0" speed="13.89" length="125.37" shape="402.65,298.51 513.82,240.57"/>
        <lane id="-86_1" index="1" speed="13.89" length="125.37" shape="404.13,301.35 515.30,243.40"/>
    </edge>
    <edge id="-9" from="8" to="1" priority="-1">
        <lane id="-9_0" index="0" speed="13.89" length="136.67" shape="774.12,433.29 665.46,516.18"/>
        <lane id="-9_1" index="1" speed="13.89" length="136.67" shape="772.18,430.75 663.52,513.64"/>
    </edge>
    <edge id="-92" from="91" to="35" priority="-1">
        <lane id="-92_0" index="0" speed="13.89" length="132.95" shape="621.81,357.60 538.75,253.79"/>
        <lane id="-92_1" index="1" speed="13.89" length="132.95" shape="624.31,355.61 541.25,251.79"/>
    </edge>
    <edge id="-98" from="97" to="35" priority="-1">
        <lane id="-98_0" index="0" speed="13.89" length="78.46" shape="504.12,152.84 532.33,226.06"/>
        <lane id="-98_1" index="1" speed="13.89" length="78.46" shape="501.14,153.99 529.34,227.21"/>
    </edge>
    <edge id="-99" from="21" to="61" priority="-1">
        <lane id="-99_0" index="0" speed="13.89" length="155.09" shape="293.37,442.46 383.24,316.07"/>
        <lane id="-99_1" index="1" speed="13.89" length="155.09" shape="295.98,444.31 385.85,317.92"/>
    </edge>
    <edge id="10" from="2" to="8" priority="-1">
        <lane id="10_0" index="0" speed="13.89" length="151.02" shape="808.17,584.26 780.57,435.78"/>
        <lane id="10_1" index="1" speed="13.89" length="151.02" shape="811.31,583.67 783.72,435.19"/>
    </edge>
    <edge id="101" from="65" to="91" priority="-1">
        <lane id="101_0" index="0" speed="13.89" length="179.13" shape="820.33,299.98 653.49,365.20"/>
        <lane id="101_1" index="1" speed="13.89" length="179.13" shape="819.17,297.00 652.33,362.22"/>
    </edge>
    <edge id="107" from="65" to="106" priority="-1">
        <lane id="107_0" index="0" speed="13.89" length="215.72" shape="848.03,289.12 1041.72,384.09"/>
        <lane id="107_1" index="1" speed="13.89" length="215.72" shape="846.62,291.99 1040.31,386.97"/>
    </edge>
    <edge id="109" from="11" to="108" priority="-1">
        <lane id="109_0" index="0" speed="13.89" length="111.94" shape="854.87,712.78 905.02,812.85"/>
        <lane id="109_1" index="1" speed="13.89" length="111.94" shape="852.01,714.21 902.16,814.29"/>
    </edge>
    <edge id="12" from="2" to="11" priority="-1">
        <lane id="12_0" index="0" speed="13.89" length="84.74" shape="824.33,612.15 846.82,693.84"/>
        <lane id="12_1" index="1" speed="13.89" length="84.74" shape="821.24,612.99 843.73,694.69"/>
    </edge>
    <edge id="129" from="11" to="128" priority="-1">
        <lane id="129_0" index="0" speed="13.89" length="211.79" shape="839.42,716.52 715.01,887.92"/>
        <lane id="129_1" index="1" speed="13.89" length="211.79" shape="836.83,714.64 712.42,886.04"/>
    </edge>
    <edge id="130" from="68" to="70" priority="-1">
        <lane id="130_0" index="0" speed="13.89" length="125.02" shape="1164.07,726.29 1094.57,830.20"/>
        <lane id="130_1" index="1" speed="13.89" length="125.02" shape="1161.41,724.51 1091.91,828.42"/>
    </edge>
    <edge id="132" from="68" to="131" priority="-1">
        <lane id="132_0" index="0" speed="13.89" length="173.67" shape="1169.79,705.63 1308.02,600.48"/>
        <lane id="132_1" index="1" speed="13.89" length="173.67" shape="1171.73,708.18 1309.95,603.03"/>
    </edge>
    <edge id="133" from="70" to="108" priority="-1">
        <lane id="133_0" index="0" speed="13.89" length="162.83" shape="1066.36,844.83 904.97,823.24"/>
        <lane id="133_1" index="1" speed="13.89" length="162.83" shape="1066.78,841.66 905.39,820.06"/>
    </edge>
    <edge id="134" from="76" to="82" priority="-1">
        <lane id="134_0" index="0" speed="13.89" length="192.48" shape="335.16,918.81 481.30,1044.08"/>
        <lane id="134_1" index="1" speed="13.89" length="192.48" shape="333.08,921.24 479.22,1046.51"/>
    </edge>
    <edge id="136" from="76" to="135" priority="-1">
        <lane id="136_0" index="0" speed="13.89" length="121.82" shape="320.92,926.56 239.83,1017.46"/>
        <lane id="136_1" index="1" speed="13.89" length="121.82" shape="318.53,924.43 237.44,1015.33"/>
    </edge>
    <edge id="140" from="82" to="139" priority="-1">
        <lane id="140_0" index="0" speed="13.89" length="206.21" shape="494.60,1060.42 568.00,1253.12"/>
        <lane id="140_1" index="1" speed="13.89" length="206.21" shape="491.61,1061.56 565.01,1254.26"/>
    </edge>
    <edge id="16" from="2" to="15" priority="-1">
        <lane id="16_0" index="0" speed="13.89" length="182.13" shape="830.83,597.61 1009.76,631.59"/>
        <lane id="16_1" index="1" speed="13.89" length="182.13" shape="830.23,600.75 1009.16,634.74"/>
    </edge>
    <edge id="18" from="4" to="17" priority="-1">
        <lane id="18_0" index="0" speed="13.89" length="135.48" shape="581.13,748.51 451.46,787.80"/>
        <lane id="18_1" index="1" speed="13.89" length="135.48" shape="580.20,745.45 450.54,784.74"/>
    </edge>
    <edge id="20" from="4" to="19" priority="-1">
        <lane id="20_0" index="0" speed="13.89" length="104.67" shape="595.73,754.81 577.09,857.81"/>
        <lane id="20_1" index="1" speed="13.89" length="104.67" shape="592.58,754.24 573.94,857.24"/>
    </edge>
    <edge id="214" from="91" to="213" priority="-1">
        <lane id="214_0" index="0" speed="13.89" length="175.87" shape="636.23,349.02 689.49,181.41"/>
        <lane id="214_1" index="1" speed="13.89" length="175.87" shape="639.28,349.99 692.54,182.38"/>
    </edge>
    <edge id="216" from="97" to="215" priority="-1">
        <lane id="216_0" index="0" speed="13.89" length="179.16" shape="488.12,154.41 367.38,286.77"/>
        <lane id="216_1" index="1" speed="13.89" length="179.16" shape="485.76,152.25 365.01,284.61"/>
    </edge>
    <edge id="217" from="97" to="213" priority="-1">
        <lane id="217_0" index="0" speed="13.89" length="176.41" shape="509.80,138.05 684.25,164.27"/>
        <lane id="217_1" index="1" speed="13.89" length="176.41" shape="509.32,141.22 683.77,167.44"/>
    </edge>
    <edge id="22" from="6" to="21" priority="-1">
        <lane id="22_0" index="0" speed="13.89" length="172.74" shape="475.57,452.15 303.02,460.14"/>
        <lane id="22_1" index="1" speed="13.89" length="172.74" shape="475.42,448.96 302.87,456.94"/>
    </edge>
    <edge id="223" from="97" to="222" priority="-1">
        <lane id="223_0" index="0" speed="13.89" length="95.71" shape="487.19,134.57 456.93,43.77"/>
        <lane id="223_1" index="1" speed="13.89" length="95.71" shape="490.23,133.56 459.97,42.76"/>
    </edge>
    <edge id="239" from="61" to="238" priority="-1">
        <lane id="239_0" index="0" speed="13.89" length="139.59" shape="380.77,309.35 245.45,275.10"/>
        <lane id="239_1" index="1" speed="13.89" length="139.59" shape="381.56,306.25 246.24,272.00"/>
    </edge>
    <edge id="241" from="106" to="240" priority="-1">
        <lane id="241_0" index="0" speed="13.89" length="88.82" shape="1048.72,379.23 1066.67,292.25"/>
        <lane id="241_1" index="1" speed="13.89" length="88.82" shape="1051.85,379.88 1069.80,292.89"/>
    </edge>
    <edge id="247" from="106" to="246" priority="-1">
        <lane id="247_0" index="0" speed="13.89" length="86.06" shape="1063.13,386.11 1147.15,367.50"/>
        <lane id="247_1" index="1" speed="13.89" length="86.06" shape="1063.82,389.23 1147.84,370.62"/>
    </edge>
    <edge id="251" from="131" to="250" priority="-1">
        <lane id="251_0" index="0" speed="13.89" length="136.63" shape="1338.38,586.25 1472.49,560.17"/>
        <lane id="251_1" index="1" speed="13.89" length="136.63" shape="1338.99,589.40 1473.10,563.31"/>
    </edge>
    <edge id="253" from="131" to="252" priority="-1">
        <lane id="253_0" index="0" speed="13.89" length="189.08" shape="1315.42,580.52 1257.57,400.50"/>
        <lane id="253_1" index="1" speed="13.89" length="189.08" shape="1318.47,579.54 1260.61,399.53"/>
    </edge>
    <edge id="255" from="131" to="254" priority="-1">
        <lane id="255_0" index="0" speed="13.89" length="211.24" shape="1337.93,602.11 1473.42,764.17"/>
        <lane id="255_1" index="1" speed="13.89" length="211.24" shape="1335.48,604.16 1470.97,766.22"/>
    </edge>
    <edge id="277" from="131" to="276" priority="-1">
        <lane id="277_0" index="0" speed="13.89" length="106.40" shape="1306.73,594.27 1203.48,568.59"/>
        <lane id="277_1" index="1" speed="13.89" length="106.40" shape="1307.51,591.17 1204.26,565.49"/>
    </edge>
    <edge id="279" from="135" to="278" priority="-1">
        <lane id="279_0" index="0" speed="13.89" length="96.09" shape="243.44,1029.51 311.03,1097.80"/>
        <lane id="279_1" index="1" speed="13.89" length="96.09" shape="241.16,1031.76 308.76,1100.05"/>
    </edge>
    <edge id="281" from="135" to="280" priority="-1">
        <lane id="281_0" index="0" speed="13.89" length="221.08" shape="215.53,1033.08 11.89,1119.15"/>
        <lane id="281_1" index="1" speed="13.89" length="221.08" shape="214.29,1030.13 10.64,1116.20"/>
    </edge>
    <edge id="283" from="135" to="282" priority="-1">
        <lane id="283_0" index="0" speed="13.89" length="160.61" shape="215.64,1016.21 96.31,908.71"/>
        <lane id="283_1" index="1" speed="13.89" length="160.61" shape="217.78,1013.83 98.45,906.33"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" speed="13.89" length="151.57" shape="666.17,523.04 803.02,588.21"/>
        <lane id="3_1" index="1" speed="13.89" length="151.57" shape="664.80,525.93 801.65,591.10"/>
    </edge>
    <edge id="30" from="6" to="29" priority="-1">
        <lane id="30_0" index="0" speed="13.89" length="116.82" shape="490.66,461.12 450.14,570.69"/>
        <lane id="30_1" index="1" speed="13.89" length="116.82" shape="487.65,460.01 447.14,569.58"/>
    </edge>
    <edge id="36" from="6" to="35" priority="-1">
        <lane id="36_0" index="0" speed="13.89" length="176.57" shape="489.82,426.86 523.25,253.48"/>
        <lane id="36_1" index="1" speed="13.89" length="176.57" shape="492.96,427.46 526.39,254.08"/>
    </edge>
    <edge id="381" from="135" to="380" priority="-1">
        <lane id="381_0" index="0" speed="13.89" length="206.44" shape="229.67,1039.69 177.73,1239.48"/>
        <lane id="381_1" index="1" speed="13.89" length="206.44" shape="226.58,1038.88 174.63,1238.67"/>
    </edge>
    <edge id="383" from="139" to="382" priority="-1">
        <lane id="383_0" index="0" speed="13.89" length="215.23" shape="574.68,1272.88 633.89,1479.81"/>
        <lane id="383_1" index="1" speed="13.89" length="215.23" shape="571.60,1273.76 630.82,1480.69"/>
    </edge>
    <edge id="389" from="139" to="388" priority="-1">
        <lane id="389_0" index="0" speed="13.89" length="138.12" shape="575.19,1255.76 696.16,1189.08"/>
        <lane id="389_1" index="1" speed="13.89" length="138.12" shape="576.74,1258.56 697.70,1191.89"/>
    </edge>
    <edge id="396" from="29" to="395" priority="-1">
        <lane id="396_0" index="0" speed="13.89" length="182.61" shape="426.87,576.48 274.23,476.25"/>
        <lane id="396_1" index="1" speed="13.89" length="182.61" shape="428.62,573.80 275.98,473.58"/>
    </edge>
    <edge id="416" from="29" to="415" priority="-1">
        <lane id="416_0" index="0" speed="13.89" length="153.84" shape="430.29,592.43 297.58,670.25"/>
        <lane id="416_1" index="1" speed="13.89" length="153.84" shape="428.67,589.67 295.96,667.49"/>
    </edge>
    <edge id="420" from="213" to="419" priority="-1">
        <lane id="420_0" index="0" speed="13.89" length="160.36" shape="688.71,158.98 638.43,6.71"/>
        <lane id="420_1" index="1" speed="13.89" length="160.36" shape="691.74,157.98 641.47,5.71"/>
    </edge>
    <edge id="422" from="213" to="421" priority="-1">
        <lane id="422_0" index="0" speed="13.89" length="155.20" shape="710.73,173.65 842.03,256.39"/>
        <lane id="422_1" index="1" speed="13.89" length="155.20" shape="709.02,176.35 840.32,259.10"/>
    </edge>
    <edge id="429" from="222" to="428" priority="-1">
        <lane id="429_0" index="0" speed="13.89" length="117.92" shape="449.92,41.31 350.93,105.38"/>
        <lane id="429_1" index="1" speed="13.89" length="117.92" shape="448.18,38.63 349.19,102.69"/>
    </edge>
    <edge id="430" from="222" to="419" priority="-1">
        <lane id="430_0" index="0" speed="13.89" length="169.22" shape="468.15,24.00 635.07,-3.83"/>
        <lane id="430_1" index="1" speed="13.89" length="169.22" shape="468.68,27.15 635.60,-0.68"/>
    </edge>
    <edge id="431" from="238" to="395" priority="-1">
        <lane id="431_0" index="0" speed="13.89" length="177.23" shape="240.18,279.86 266.07,455.19"/>
        <lane id="431_1" index="1" speed="13.89" length="177.23" shape="237.02,280.33 262.90,455.66"/>
    </edge>
    <edge id="432" from="238" to="428" priority="-1">
        <lane id="432_0" index="0" speed="13.89" length="186.02" shape="236.99,253.51 342.58,100.36"/>
        <lane id="432_1" index="1" speed="13.89" length="186.02" shape="239.63,255.33 345.21,102.18"/>
    </edge>
    <edge id="436" from="238" to="435" priority="-1">
        <lane id="436_0" index="0" speed="13.89" length="181.10" shape="223.88,272.73 43.41,287.83"/>
        <lane id="436_1" index="1" speed="13.89" length="181.10" shape="223.61,269.54 43.14,284.64"/>
    </edge>
    <edge id="437" from="240" to="246" priority="-1">
        <lane id="437_0" index="0" speed="13.89" length="97.57" shape="1085.42,286.45 1155.61,354.23"/>
        <lane id="437_1" index="1" speed="13.89" length="97.57" shape="1083.19,288.76 1153.38,356.54"/>
    </edge>
    <edge id="439" from="246" to="252" priority="-1">
        <lane id="439_0" index="0" speed="13.89" length="83.50" shape="1178.57,367.88 1259.04,390.20"/>
        <lane id="439_1" index="1" speed="13.89" length="83.50" shape="1177.72,370.96 1258.18,393.29"/>
    </edge>
    <edge id="440" from="246" to="276" priority="-1">
        <lane id="440_0" index="0" speed="13.89" length="168.90" shape="1170.82,381.81 1199.24,548.30"/>
        <lane id="440_1" index="1" speed="13.89" length="168.90" shape="1167.67,382.35 1196.08,548.84"/>
    </edge>
    <edge id="465" from="276" to="464" priority="-1">
        <lane id="465_0" index="0" speed="13.89" length="169.60" shape="1183.04,564.50 1015.86,535.96"/>
        <lane id="465_1" index="1" speed="13.89" length="169.60" shape="1183.58,561.34 1016.40,532.81"/>
    </edge>
    <edge id="469" from="380" to="280" priority="-1">
        <lane id="469_0" index="0" speed="13.89" length="190.68" shape="155.83,1246.89 5.61,1129.44"/>
        <lane id="469_1" index="1" speed="13.89" length="190.68" shape="157.80,1244.37 7.59,1126.92"/>
    </edge>
    <edge id="471" from="380" to="470" priority="-1">
        <lane id="471_0" index="0" speed="13.89" length="197.70" shape="180.62,1250.16 368.35,1312.17"/>
        <lane id="471_1" index="1" speed="13.89" length="197.70" shape="179.62,1253.20 367.34,1315.21"/>
    </edge>
    <edge id="481" from="380" to="480" priority="-1">
        <lane id="481_0" index="0" speed="13.89" length="108.71" shape="169.42,1262.12 118.11,1357.96"/>
        <lane id="481_1" index="1" speed="13.89" length="108.71" shape="166.60,1260.61 115.29,1356.45"/>
    </edge>
    <edge id="485" from="382" to="484" priority="-1">
        <lane id="485_0" index="0" speed="13.89" length="168.21" shape="645.80,1487.19 813.89,1493.59"/>
        <lane id="485_1" index="1" speed="13.89" length="168.21" shape="645.68,1490.39 813.77,1496.79"/>
    </edge>
    <edge id="487" from="382" to="486" priority="-1">
        <lane id="487_0" index="0" speed="13.89" length="96.87" shape="622.80,1498.54 528.32,1519.95"/>
        <lane id="487_1" index="1" speed="13.89" length="96.87" shape="622.09,1495.42 527.61,1516.83"/>
    </edge>
    <edge id="495" from="382" to="494" priority="-1">
        <lane id="495_0" index="0" speed="13.89" length="99.03" shape="641.19,1502.54 673.88,1596.02"/>
        <lane id="495_1" index="1" speed="13.89" length="99.03" shape="638.17,1503.59 670.86,1597.07"/>
    </edge>
    <edge id="497" from="388" to="496" priority="-1">
        <lane id="497_0" index="0" speed="13.89" length="221.23" shape="716.21,1170.49 847.49,992.42"/>
        <lane id="497_1" index="1" speed="13.89" length="221.23" shape="718.78,1172.39 850.06,994.32"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" speed="13.89" length="206.69" shape="652.69,533.71 600.15,733.61"/>
        <lane id="5_1" index="1" speed="13.89" length="206.69" shape="649.60,532.90 597.05,732.80"/>
    </edge>
    <edge id="501" from="388" to="500" priority="-1">
        <lane id="501_0" index="0" speed="13.89" length="117.21" shape="716.72,1199.32 733.45,1315.33"/>
        <lane id="501_1" index="1" speed="13.89" length="117.21" shape="713.56,1199.78 730.28,1315.79"/>
    </edge>
    <edge id="507" from="388" to="506" priority="-1">
        <lane id="507_0" index="0" speed="13.89" length="132.06" shape="698.88,1178.15 628.36,1066.49"/>
        <lane id="507_1" index="1" speed="13.89" length="132.06" shape="701.59,1176.44 631.07,1064.78"/>
    </edge>
    <edge id="509" from="388" to="508" priority="-1">
        <lane id="509_0" index="0" speed="13.89" length="108.66" shape="726.86,1181.92 835.52,1180.79"/>
        <lane id="509_1" index="1" speed="13.89" length="108.66" shape="726.90,1185.12 835.55,1183.99"/>
    </edge>
    <edge id="612" from="395" to="415" priority="-1">
        <lane id="612_0" index="0" speed="13.89" length="179.19" shape="268.80,479.53 286.39,657.85"/>
        <lane id="612_1" index="1" speed="13.89" length="179.19" shape="265.62,479.84 283.21,658.17"/>
    </edge>
    <edge id="614" from="415" to="613" priority="-1">
        <lane id="614_0" index="0" speed="13.89" length="110.80" shape="276.28,686.06 195.11,761.48"/>
        <lane id="614_1" index="1" speed="13.89" length="110.80" shape="274.10,683.72 192.93,759.13"/>
    </edge>
    <edge id="62" from="6" to="61" priority="-1">
        <lane id="62_0" index="0" speed="13.89" length="136.31" shape="476.00,433.57 398.41,321.49"/>
        <lane id="62_1" index="1" speed="13.89" length="136.31" shape="478.63,431.75 401.04,319.67"/>
    </edge>
    <edge id="646" from="415" to="645" priority="-1">
        <lane id="646_0" index="0" speed="13.89" length="229.19" shape="267.47,671.58 57.61,579.46"/>
        <lane id="646_1" index="1" speed="13.89" length="229.19" shape="268.76,668.65 58.90,576.53"/>
    </edge>
    <edge id="66" from="8" to="65" priority="-1">
        <lane id="66_0" index="0" speed="13.89" length="117.79" shape="780.41,413.50 824.62,304.32"/>
        <lane id="66_1" index="1" speed="13.89" length="117.79" shape="783.38,414.70 827.59,305.52"/>
    </edge>
    <edge id="69" from="15" to="68" priority="-1">
        <lane id="69_0" index="0" speed="13.89" length="137.70" shape="1035.91,642.27 1158.52,704.94"/>
        <lane id="69_1" index="1" speed="13.89" length="137.70" shape="1034.46,645.12 1157.07,707.79"/>
    </edge>
    <edge id="7" from="1" to="6" priority="-1">
        <lane id="7_0" index="0" speed="13.89" length="156.33" shape="640.53,521.56 498.79,455.61"/>
        <lane id="7_1" index="1" speed="13.89" length="156.33" shape="641.88,518.66 500.14,452.71"/>
    </edge>
    <edge id="71" from="15" to="70" priority="-1">
        <lane id="71_0" index="0" speed="13.89" length="177.46" shape="1026.93,654.72 1080.30,823.97"/>
        <lane id="71_1" index="1" speed="13.89" length="177.46" shape="1023.88,655.69 1077.25,824.93"/>
    </edge>
    <edge id="72" from="17" to="19" priority="-1">
        <lane id="72_0" index="0" speed="13.89" length="128.19" shape="450.73,793.90 561.10,859.10"/>
        <lane id="72_1" index="1" speed="13.89" length="128.19" shape="449.10,796.66 559.47,861.85"/>
    </edge>
    <edge id="73" from="17" to="29" priority="-1">
        <lane id="73_0" index="0" speed="13.89" length="179.67" shape="428.08,775.36 435.97,595.86"/>
        <lane id="73_1" index="1" speed="13.89" length="179.67" shape="431.27,775.50 439.17,596.00"/>
    </edge>
    <edge id="77" from="17" to="76" priority="-1">
        <lane id="77_0" index="0" speed="13.89" length="147.14" shape="429.87,798.85 334.54,910.93"/>
        <lane id="77_1" index="1" speed="13.89" length="147.14" shape="427.44,796.78 332.10,908.85"/>
    </edge>
    <edge id="83" from="19" to="82" priority="-1">
        <lane id="83_0" index="0" speed="13.89" length="181.07" shape="570.49,880.74 497.24,1046.34"/>
        <lane id="83_1" index="1" speed="13.89" length="181.07" shape="567.56,879.45 494.31,1045.05"/>
    </edge>
    <edge id="86" from="35" to="61" priority="-1">
        <lane id="86_0" index="0" speed="13.89" length="125.37" shape="518.26,249.08 407.09,307.02"/>
        <lane id="86_1" index="1" speed="13.89" length="125.37" shape="516.78,246.24 405.61,304.19"/>
    </edge>
    <edge id="9" from="1" to="8" priority="-1">
        <lane id="9_0" index="0" speed="13.89" length="136.67" shape="659.64,508.55 768.30,425.66"/>
        <lane id="9_1" index="1" speed="13.89" length="136.67" shape="661.58,511.09 770.24,428.20"/>
    </edge>
    <edge id="92" from="35" to="91" priority="-1">
        <lane id="92_0" index="0" speed="13.89" length="132.95" shape="546.24,247.80 629.31,351.61"/>
        <lane id="92_1" index="1" speed="13.89" length="132.95" shape="543.75,249.79 626.81,353.61"/>
    </edge>
    <edge id="98" from="35" to="97" priority="-1">
        <lane id="98_0" index="0" speed="13.89" length="78.46" shape="523.37,229.51 495.16,156.29"/>
        <lane id="98_1" index="1" speed="13.89" length="78.46" shape="526.35,228.36 498.15,155.14"/>
    </edge>
    <edge id="99" from="61" to="21" priority="-1">
        <lane id="99_0" index="0" speed="13.89" length="155.09" shape="391.07,321.63 301.20,448.02"/>
        <lane id="99_1" index="1" speed="13.89" length="155.09" shape="388.46,319.78 298.59,446.17"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="106" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrGGG"/>
        <phase duration="3"  state="yyyrrGyy"/>
        <phase duration="42" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyGrr"/>
    </tlLogic>
    <tlLogic id="11" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="Gyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="Grrrrryyy"/>
    </tlLogic>
    <tlLogic id="131" type="static" programID="0" offset="0">
        <phase duration="21" state="GGGGgrrrrrGGGggrrrrrrrrrr"/>
        <phase duration="3"  state="yyyygrrrrryyyggrrrrrrrrrr"/>
        <phase duration="6"  state="rrrrGrrrrrrrrGGrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrryyrrrrrrrrrr"/>
        <phase duration="21" state="rrrrrGGGGgrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="rrrrryyyygrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrrrrrrrGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrrrrrrrryrrrrrrrryyrrrrr"/>
        <phase duration="21" state="GrrrrrrrrrrrrrrrrrrrGGGGG"/>
        <phase duration="3"  state="Grrrrrrrrrrrrrrrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="135" type="static" programID="0" offset="0">
        <phase duration="21" state="GGGGgrrrrrGGGggrrrrrrrrrr"/>
        <phase duration="3"  state="yyyygrrrrryyyggrrrrrrrrrr"/>
        <phase duration="6"  state="rrrrGrrrrrrrrGGrrrrrrrrrr"/>
        <phase duration="3"  state="rrrryrrrrrrrryyrrrrrrrrrr"/>
        <phase duration="21" state="rrrrrGGGGgrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="rrrrryyyygrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrrrrrrrGrrrrrrrrGGrrrrr"/>
        <phase duration="3"  state="rrrrrrrrryrrrrrrrryyrrrrr"/>
        <phase duration="21" state="GrrrrrrrrrrrrrrrrrrrGGGGG"/>
        <phase duration="3"  state="Grrrrrrrrrrrrrrrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="139" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="15" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrrGyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyGrrrrr"/>
    </tlLogic>
    <tlLogic id="17" type="static" programID="0" offset="0">
        <phase duration="27" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrrGyyy"/>
        <phase duration="27" state="rrrrrrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrrrrrryyyyyrrr"/>
        <phase duration="27" state="GGGGGrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyGrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="19" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrGGG"/>
        <phase duration="3"  state="yyyrrGyy"/>
        <phase duration="42" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyGrr"/>
    </tlLogic>
    <tlLogic id="2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="213" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="222" type="static" programID="0" offset="0">
        <phase duration="42" state="rrGGGGGg"/>
        <phase duration="3"  state="rrGyyyyy"/>
        <phase duration="42" state="GGGrrrrr"/>
        <phase duration="3"  state="yyGrrrrr"/>
    </tlLogic>
    <tlLogic id="238" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="246" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrGGGgrrrrgGGg"/>
        <phase duration="3"  state="rrrryyygrrrrgyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrgrrG"/>
        <phase duration="3"  state="rrrrrrryrrrryrry"/>
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="276" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="29" type="static" programID="0" offset="0">
        <phase duration="24" state="GGggrrrrrrrrGGGG"/>
        <phase duration="3"  state="GGggrrrrrrrryyyy"/>
        <phase duration="6"  state="GGGGrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrr"/>
        <phase duration="24" state="rrrrrrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrrrrrrGyyyyrrr"/>
        <phase duration="24" state="rrrrGGGGGrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="35" type="static" programID="0" offset="0">
        <phase duration="24" state="GGGGGGggrrrrrrrr"/>
        <phase duration="3"  state="yyyyGGggrrrrrrrr"/>
        <phase duration="6"  state="rrrrGGGGrrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrr"/>
        <phase duration="24" state="GrrrrrrrrrrrGGGG"/>
        <phase duration="3"  state="yrrrrrrrrrrrGyyy"/>
        <phase duration="24" state="rrrrrrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrrrrrryyyyyrrr"/>
    </tlLogic>
    <tlLogic id="380" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="382" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="388" type="static" programID="0" offset="0">
        <phase duration="21" state="GGGggrrrrrrrrrrGGGGgrrrrrr"/>
        <phase duration="3"  state="yyyggrrrrrrrrrryyyygrrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrrrrrrrGrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrrrrrrrrrryrrrrrr"/>
        <phase duration="21" state="rrrrrGGGggrrrrrrrrrrGGGGGg"/>
        <phase duration="3"  state="rrrrryyyggrrrrrrrrrryyyyyg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrrrrrrrrrrry"/>
        <phase duration="21" state="rrrrrrrrrrGGGGGGrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrryyyyyGrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="395" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrGGG"/>
        <phase duration="3"  state="yyyrrGyy"/>
        <phase duration="42" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyGrr"/>
    </tlLogic>
    <tlLogic id="4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="415" type="static" programID="0" offset="0">
        <phase duration="24" state="GGggrrrrrrrrGGGG"/>
        <phase duration="3"  state="GGggrrrrrrrryyyy"/>
        <phase duration="6"  state="GGGGrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrr"/>
        <phase duration="24" state="rrrrGGGGGrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyGrrrrrrr"/>
        <phase duration="24" state="rrrrrrrrGGGGGrrr"/>
        <phase duration="3"  state="rrrrrrrryyyyGrrr"/>
    </tlLogic>
    <tlLogic id="6" type="static" programID="0" offset="0">
        <phase duration="21" state="rrrrrrGGGggrrrrrrrrrrGGGGg"/>
        <phase duration="3"  state="rrrrrryyyggrrrrrrrrrryyyyg"/>
        <phase duration="6"  state="rrrrrrrrrGGrrrrrrrrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrrrryyrrrrrrrrrrrrrry"/>
        <phase duration="21" state="GGGGGgrrrrrGGGggrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyygrrrrryyyggrrrrrrrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrrrGGrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrrrryyrrrrrrrrrr"/>
        <phase duration="21" state="rrrrrrrrrrrrrrrrGGGGGGrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrrrrryyyyyGrrrr"/>
    </tlLogic>
    <tlLogic id="61" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="65" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrr"/>
        <phase duration="3"  state="Gyyyyyrr"/>
        <phase duration="42" state="GrrrrrGG"/>
        <phase duration="3"  state="Grrrrryy"/>
    </tlLogic>
    <tlLogic id="68" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="70" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrGGG"/>
        <phase duration="3"  state="yyyrrGyy"/>
        <phase duration="42" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyGrr"/>
    </tlLogic>
    <tlLogic id="76" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrrGyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyGrrrrr"/>
    </tlLogic>
    <tlLogic id="8" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGGGg"/>
        <phase duration="3"  state="rrrGyyyyy"/>
        <phase duration="42" state="GGGGrrrrr"/>
        <phase duration="3"  state="yyyGrrrrr"/>
    </tlLogic>
    <tlLogic id="82" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="91" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrGGG"/>
        <phase duration="3"  state="yyyrrGyy"/>
        <phase duration="42" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyGrr"/>
    </tlLogic>
    <tlLogic id="97" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="651.03" y="521.15" incLanes="-3_0 -3_1 -9_0 -9_1 -7_0 -7_1 -5_0 -5_1" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_16_0 :1_4_0 :1_5_0 :1_5_1 :1_17_0 :1_8_0 :1_9_0 :1_9_1 :1_18_0 :1_12_0 :1_13_0 :1_13_1 :1_19_0" shape="661.36,533.16 666.86,521.60 665.21,520.37 664.95,519.70 665.06,518.99 665.56,518.24 666.43,517.45 658.67,507.28 655.95,509.18 653.42,510.60 651.09,511.53 648.95,511.97 647.01,511.93 645.25,511.40 639.85,523.01 641.69,524.63 642.17,525.82 642.36,527.25 642.25,528.93 641.86,530.87 654.24,534.12 655.48,532.29 656.53,531.94 657.85,531.97 659.46,532.38">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="106" type="traffic_light" x="1050.61" y="393.80" incLanes="-247_0 -247_1 -241_0 -241_1 107_0 107_1" intLanes=":106_0_0 :106_0_1 :106_8_0 :106_3_0 :106_4_0 :106_5_0 :106_6_0 :106_6_1" shape="1065.55,397.05 1062.78,384.55 1060.70,384.59 1060.05,384.22 1059.67,383.58 1059.55,382.67 1059.68,381.50 1047.15,378.91 1046.12,381.77 1045.40,382.60 1044.54,383.02 1043.55,383.04 1042.42,382.66 1036.78,394.15 1042.44,396.79 1046.87,398.42 1050.74,399.16 1054.70,399.10 1059.42,398.36">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="108" type="priority" x="902.25" y="818.03" incLanes="133_0 133_1 109_0 109_1" intLanes=":108_0_0 :108_0_1 :108_2_0 :108_2_1" shape="904.76,824.82 906.45,812.14 895.01,817.87 896.12,819.75 897.44,821.33 898.96,822.64 900.69,823.65 902.62,824.38">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="11" type="traffic_light" x="844.07" y="701.94" incLanes="-109_0 -109_1 12_0 12_1 -129_0 -129_1" intLanes=":11_0_0 :11_1_0 :11_1_1 :11_3_0 :11_3_1 :11_9_0 :11_6_0 :11_6_1 :11_8_0" shape="844.86,717.80 856.30,712.06 854.32,708.21 852.82,705.37 851.64,703.01 850.61,700.58 849.57,697.56 848.36,693.42 836.02,696.81 835.86,699.99 835.14,702.02 833.98,704.36 832.38,707.00 830.36,709.94 840.72,717.46 842.22,716.06 842.93,715.92 843.60,716.17 844.24,716.79">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="128" type="priority" x="711.13" y="885.10" incLanes="129_0 129_1" intLanes=":128_0_0" shape="711.13,885.10 716.31,888.86 711.13,885.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="131" type="traffic_light" x="1324.73" y="593.80" incLanes="-255_0 -255_1 -251_0 -251_1 -253_0 -253_1 -277_0 -277_1 132_0 132_1" intLanes=":131_0_0 :131_1_0 :131_2_0 :131_2_1 :131_25_0 :131_5_0 :131_6_0 :131_7_0 :131_7_1 :131_26_0 :131_10_0 :131_11_0 :131_11_1 :131_27_0 :131_28_0 :131_15_0 :131_16_0 :131_16_1 :131_29_0 :131_30_0 :131_20_0 :131_21_0 :131_22_0 :131_22_1 :131_24_0" shape="1329.34,609.29 1339.16,601.08 1338.17,599.29 1338.22,598.59 1338.62,598.01 1339.39,597.57 1340.52,597.25 1338.08,584.68 1335.25,584.96 1332.75,584.62 1330.58,583.66 1328.75,582.09 1327.25,579.90 1326.08,577.09 1313.90,581.01 1313.94,582.97 1313.39,583.51 1312.46,583.76 1311.14,583.73 1309.44,583.40 1306.35,595.82 1308.15,596.63 1308.46,597.15 1308.38,597.76 1307.91,598.44 1307.05,599.21 1314.80,609.40 1317.68,607.51 1320.39,606.36 1322.90,605.97 1325.23,606.33 1327.38,607.43">
        <request index="0"  response="0000000000000000000000000" foes="0000000000000000001000000" cont="0"/>
        <request index="1"  response="0000010000000000000000000" foes="1111110000010000111000000" cont="0"/>
        <request index="2"  response="0000001000000000000000000" foes="1111001111110001111000000" cont="0"/>
        <request index="3"  response="0000001000000001000000000" foes="1111001111110001111000000" cont="0"/>
        <request index="4"  response="0000001000001101000000000" foes="1110001110001101111000000" cont="1"/>
        <request index="5"  response="0000000000001100000000000" foes="0000000000001100000000000" cont="0"/>
        <request index="6"  response="0000000000001100000011111" foes="1000001000001100000011111" cont="0"/>
        <request index="7"  response="0110000000111100000011110" foes="0111111000111100000011110" cont="0"/>
        <request index="8"  response="0110000000111100000011110" foes="0111111000111100000011110" cont="0"/>
        <request index="9"  response="0110000110111100000011100" foes="0110000110111100000011100" cont="1"/>
        <request index="10" response="0000000000000000000000000" foes="0110000110000000000000000" cont="0"/>
        <request index="11" response="0000000000000001000000000" foes="1110001110000001111110000" cont="0"/>
        <request index="12" response="0000001000000001000000000" foes="1110001110000001111110000" cont="0"/>
        <request index="13" response="0000011000000001000001110" foes="1110011110000001110001110" cont="1"/>
        <request index="14" response="0000011000000001000001100" foes="0001011110000001110001100" cont="1"/>
        <request index="15" response="0000000000000000000001100" foes="0001000000000000000001100" cont="0"/>
        <request index="16" response="0000000000111110000011100" foes="0111000000111111000011100" cont="0"/>
        <request index="17" response="0000000000111110000011100" foes="0111000000111111000011100" cont="0"/>
        <request index="18" response="0110000000111100111011100" foes="1111000000111100111011100" cont="1"/>
        <request index="19" response="0110000000110000110000010" foes="1111000000110000110000010" cont="1"/>
        <request index="20" response="0000000000000000110000010" foes="0000000000000000110000010" cont="0"/>
        <request index="21" response="0000011111100000110001110" foes="0000011111100000110001110" cont="0"/>
        <request index="22" response="0000011110011111000011110" foes="0000011110011111110011110" cont="0"/>
        <request index="23" response="0000011110011111000011110" foes="0000011110011111110011110" cont="0"/>
        <request index="24" response="0000011000011100001011110" foes="0000011000011100001011110" cont="0"/>
    </junction>
    <junction id="135" type="traffic_light" x="229.30" y="1022.05" incLanes="-279_0 -279_1 136_0 136_1 -283_0 -283_1 -281_0 -281_1 -381_0 -381_1" intLanes=":135_0_0 :135_1_0 :135_2_0 :135_2_1 :135_25_0 :135_5_0 :135_6_0 :135_7_0 :135_7_1 :135_26_0 :135_10_0 :135_11_0 :135_11_1 :135_27_0 :135_28_0 :135_15_0 :135_16_0 :135_16_1 :135_29_0 :135_30_0 :135_20_0 :135_21_0 :135_22_0 :135_22_1 :135_24_0" shape="235.48,1037.39 244.57,1028.38 242.67,1026.29 241.29,1024.37 240.44,1022.64 240.11,1021.09 240.30,1019.72 241.02,1018.53 231.47,1010.01 229.36,1011.10 228.05,1010.97 226.58,1010.39 224.94,1009.36 223.14,1007.88 214.57,1017.39 215.51,1019.18 215.21,1020.07 214.38,1020.97 213.04,1021.87 211.17,1022.76 216.16,1034.55 218.09,1034.12 218.67,1034.35 218.98,1034.89 219.04,1035.73 218.83,1036.87 231.22,1040.09 232.34,1037.33 233.01,1036.64 233.75,1036.43 234.58,1036.67">
        <request index="0"  response="0000000000000000000000000" foes="0000000000000000001000000" cont="0"/>
        <request index="1"  response="0000010000000000000000000" foes="1111110000010000111000000" cont="0"/>
        <request index="2"  response="0000001000000000000000000" foes="1111001111110001111000000" cont="0"/>
        <request index="3"  response="0000001000000001000000000" foes="1111001111110001111000000" cont="0"/>
        <request index="4"  response="0000001000001101000000000" foes="1110001110001101111000000" cont="1"/>
        <request index="5"  response="0000000000001100000000000" foes="0000000000001100000000000" cont="0"/>
        <request index="6"  response="0000000000001100000011111" foes="1000001000001100000011111" cont="0"/>
        <request index="7"  response="0110000000111100000011110" foes="0111111000111100000011110" cont="0"/>
        <request index="8"  response="0110000000111100000011110" foes="0111111000111100000011110" cont="0"/>
        <request index="9"  response="0110000110111100000011100" foes="0110000110111100000011100" cont="1"/>
        <request index="10" response="0000000000000000000000000" foes="0110000110000000000000000" cont="0"/>
        <request index="11" response="0000000000000001000000000" foes="1110001110000001111110000" cont="0"/>
        <request index="12" response="0000001000000001000000000" foes="1110001110000001111110000" cont="0"/>
        <request index="13" response="0000011000000001000001110" foes="1110011110000001110001110" cont="1"/>
        <request index="14" response="0000011000000001000001100" foes="0001011110000001110001100" cont="1"/>
        <request index="15" response="0000000000000000000001100" foes="0001000000000000000001100" cont="0"/>
        <request index="16" response="0000000000111110000011100" foes="0111000000111111000011100" cont="0"/>
        <request index="17" response="0000000000111110000011100" foes="0111000000111111000011100" cont="0"/>
        <request index="18" response="0110000000111100111011100" foes="1111000000111100111011100" cont="1"/>
        <request index="19" response="0110000000110000110000010" foes="1111000000110000110000010" cont="1"/>
        <request index="20" response="0000000000000000110000010" foes="0000000000000000110000010" cont="0"/>
        <request index="21" response="0000011111100000110001110" foes="0000011111100000110001110" cont="0"/>
        <request index="22" response="0000011110011111000011110" foes="0000011110011111110011110" cont="0"/>
        <request index="23" response="0000011110011111000011110" foes="0000011110011111110011110" cont="0"/>
        <request index="24" response="0000011000011100001011110" foes="0000011000011100001011110" cont="0"/>
    </junction>
    <junction id="139" type="traffic_light" x="567.56" y="1265.45" incLanes="-383_0 -383_1 -389_0 -389_1 140_0 140_1" intLanes=":139_0_0 :139_0_1 :139_9_0 :139_3_0 :139_3_1 :139_5_0 :139_6_0 :139_7_0 :139_7_1" shape="563.91,1275.96 576.22,1272.44 576.21,1269.97 576.76,1268.80 577.68,1267.68 578.96,1266.60 580.60,1265.57 574.42,1254.36 572.32,1255.02 571.44,1254.87 570.68,1254.41 570.03,1253.64 569.50,1252.55 557.53,1257.11">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="15" type="traffic_light" x="1016.55" y="637.77" incLanes="-71_0 -71_1 -69_0 -69_1 16_0 16_1" intLanes=":15_0_0 :15_0_1 :15_2_0 :15_3_0 :15_4_0 :15_4_1 :15_6_0 :15_6_1 :15_9_0" shape="1016.25,658.09 1028.46,654.24 1028.18,652.33 1028.44,651.84 1028.97,651.66 1029.76,651.80 1030.81,652.25 1036.64,640.85 1031.21,637.97 1027.20,635.74 1023.84,633.99 1020.37,632.57 1016.03,631.30 1010.06,630.02 1007.67,642.60 1010.37,644.65 1011.78,646.84 1013.23,649.82 1014.72,653.56">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="17" type="traffic_light" x="432.30" y="788.59" incLanes="-72_0 -72_1 18_0 18_1 -73_0 -73_1 -77_0 -77_1" intLanes=":17_0_0 :17_1_0 :17_1_1 :17_3_0 :17_4_0 :17_5_0 :17_5_1 :17_16_0 :17_8_0 :17_9_0 :17_10_0 :17_10_1 :17_12_0 :17_13_0 :17_13_1 :17_17_0" shape="445.03,803.55 451.54,792.52 450.06,791.27 449.92,790.71 450.18,790.20 450.85,789.74 451.93,789.33 448.22,777.08 445.43,777.81 443.17,778.17 441.42,778.15 440.18,777.76 439.47,776.99 439.27,775.85 426.48,775.29 426.35,779.01 426.21,781.86 425.85,784.20 425.05,786.37 423.62,788.72 421.34,791.59 431.09,799.89 433.79,798.94 435.87,799.28 438.44,800.16 441.49,801.58">
        <request index="0"  response="0000110001100000" foes="0000110001100000" cont="0"/>
        <request index="1"  response="1111110011100000" foes="1111110011100000" cont="0"/>
        <request index="2"  response="1111110011100000" foes="1111110011100000" cont="0"/>
        <request index="3"  response="1110001011100000" foes="1110001011100000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110000000000000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011100000" foes="1110000011101000" cont="0"/>
        <request index="10" response="1110000011100000" foes="1110000011100111" cont="0"/>
        <request index="11" response="1110000011100000" foes="1110000011100111" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000000001100000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="19" type="traffic_light" x="570.02" y="869.94" incLanes="20_0 20_1 72_0 72_1 -83_0 -83_1" intLanes=":19_0_0 :19_0_1 :19_8_0 :19_3_0 :19_4_0 :19_5_0 :19_6_0 :19_6_1" shape="578.67,858.10 566.07,855.82 565.29,857.78 564.68,858.26 563.91,858.41 562.99,858.23 561.92,857.72 555.41,868.74 557.33,870.01 558.81,871.27 559.85,872.52 560.43,873.76 560.56,874.99 560.25,876.21 571.95,881.39 574.00,876.65 575.39,873.08 576.34,870.06 577.06,866.97 577.76,863.19">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="2" type="traffic_light" x="815.91" y="599.66" incLanes="-12_0 -12_1 -16_0 -16_1 -10_0 -10_1 3_0 3_1" intLanes=":2_0_0 :2_1_0 :2_1_1 :2_16_0 :2_4_0 :2_5_0 :2_5_1 :2_17_0 :2_8_0 :2_9_0 :2_9_1 :2_18_0 :2_12_0 :2_13_0 :2_13_1 :2_19_0" shape="813.53,615.12 825.87,611.72 825.72,609.66 826.05,609.02 826.67,608.62 827.57,608.49 828.74,608.61 831.13,596.04 828.09,595.14 825.48,593.68 823.28,591.66 821.49,589.07 820.13,585.92 819.18,582.21 806.59,584.55 806.60,586.54 806.24,587.07 805.64,587.28 804.80,587.18 803.71,586.76 798.21,598.32 802.05,600.41 805.38,602.79 808.19,605.45 810.49,608.39 812.27,611.61">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="21" type="priority" x="289.67" y="455.95" incLanes="22_0 22_1 99_0 99_1" intLanes=":21_0_0 :21_0_1 :21_2_0 :21_2_1" shape="303.09,461.74 302.50,448.95 292.07,441.53 288.14,448.04 286.53,453.30 287.21,457.29 290.20,460.03 295.49,461.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="213" type="traffic_light" x="697.78" y="171.16" incLanes="-422_0 -422_1 -420_0 -420_1 217_0 217_1 214_0 214_1" intLanes=":213_0_0 :213_1_0 :213_1_1 :213_16_0 :213_4_0 :213_5_0 :213_5_1 :213_17_0 :213_8_0 :213_9_0 :213_9_1 :213_18_0 :213_12_0 :213_13_0 :213_13_1 :213_19_0" shape="704.76,183.12 711.58,172.29 707.85,169.81 705.22,167.66 703.38,165.51 702.01,162.99 700.77,159.76 699.34,155.47 687.19,159.49 687.44,161.53 687.14,162.19 686.54,162.60 685.66,162.77 684.48,162.69 682.58,175.35 684.63,175.79 686.21,176.42 687.34,177.25 688.01,178.28 688.21,179.51 687.96,180.92 700.16,184.80 701.21,182.92 701.92,182.47 702.74,182.36 703.69,182.58">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="215" type="priority" x="363.83" y="283.53" incLanes="216_0 216_1" intLanes=":215_0_0" shape="363.83,283.53 368.56,287.84 363.83,283.53">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="222" type="traffic_light" x="457.61" y="30.62" incLanes="223_0 223_1 -430_0 -430_1 -429_0 -429_1" intLanes=":222_0_0 :222_1_0 :222_2_0 :222_3_0 :222_3_1 :222_5_0 :222_5_1 :222_8_0" shape="455.42,44.28 467.56,40.23 467.16,37.64 467.41,36.67 467.97,35.91 468.83,35.37 469.99,35.04 467.89,22.42 462.43,23.37 458.40,24.26 455.15,25.33 452.06,26.80 448.50,28.91 443.84,31.91 450.79,42.66 452.80,41.87 453.63,41.97 454.34,42.41 454.94,43.18">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="238" type="traffic_light" x="233.45" y="267.11" incLanes="-431_0 -431_1 239_0 239_1 -432_0 -432_1 -436_0 -436_1" intLanes=":238_0_0 :238_1_0 :238_1_1 :238_16_0 :238_4_0 :238_5_0 :238_5_1 :238_17_0 :238_8_0 :238_9_0 :238_9_1 :238_18_0 :238_12_0 :238_13_0 :238_13_1 :238_19_0" shape="229.10,281.50 241.77,279.63 241.87,277.54 242.30,276.90 242.97,276.54 243.89,276.46 245.06,276.65 248.20,264.24 246.09,263.28 245.58,262.61 245.43,261.82 245.64,260.91 246.21,259.87 235.68,252.61 233.72,255.18 231.69,257.33 229.60,259.04 227.45,260.31 225.23,261.16 222.94,261.57 224.01,274.32 226.35,274.97 227.28,275.95 228.05,277.36 228.65,279.21">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="240" type="priority" x="1073.72" y="281.83" incLanes="-437_0 -437_1 241_0 241_1" intLanes=":240_0_0 :240_0_1 :240_2_0 :240_2_1" shape="1077.64,294.51 1086.53,285.30 1081.29,281.00 1076.71,278.86 1072.81,278.88 1069.57,281.07 1067.00,285.41 1065.10,291.92">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="246" type="traffic_light" x="1163.72" y="368.74" incLanes="-440_0 -440_1 -439_0 -439_1 437_0 437_1 247_0 247_1" intLanes=":246_0_0 :246_1_0 :246_1_1 :246_16_0 :246_4_0 :246_5_0 :246_5_1 :246_7_0 :246_8_0 :246_8_1 :246_10_0 :246_17_0 :246_12_0 :246_13_0 :246_13_1 :246_18_0" shape="1159.78,383.70 1172.40,381.55 1172.45,379.47 1172.86,378.86 1173.51,378.52 1174.42,378.45 1175.58,378.67 1179.00,366.34 1173.66,364.78 1169.74,363.36 1166.67,361.79 1163.86,359.75 1160.74,356.95 1156.72,353.08 1147.83,362.29 1148.99,363.93 1149.01,364.59 1148.65,365.14 1147.91,365.59 1146.80,365.93 1149.57,378.43 1152.34,378.02 1154.69,378.13 1156.61,378.75 1158.10,379.89 1159.15,381.54">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011111100000" foes="1110011111100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000110000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000110000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110110000001110" cont="0"/>
        <request index="8"  response="0110000000000000" foes="0110000000001000" cont="0"/>
        <request index="9"  response="0110000000000000" foes="0110000000001000" cont="0"/>
        <request index="10" response="1110000011100000" foes="1110000011101000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000110001101110" cont="1"/>
    </junction>
    <junction id="250" type="priority" x="1473.41" y="564.88" incLanes="251_0 251_1" intLanes=":250_0_0" shape="1473.41,564.88 1472.19,558.60 1473.41,564.88">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="252" type="priority" x="1261.08" y="395.75" incLanes="253_0 253_1 439_0 439_1" intLanes=":252_0_0 :252_0_1 :252_2_0 :252_2_1" shape="1256.04,400.99 1268.23,397.08 1267.40,395.02 1266.32,393.22 1264.98,391.69 1263.40,390.42 1261.56,389.41 1259.46,388.66">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="254" type="priority" x="1469.74" y="767.25" incLanes="255_0 255_1" intLanes=":254_0_0" shape="1469.74,767.25 1474.65,763.15 1469.74,767.25">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="276" type="traffic_light" x="1196.70" y="561.96" incLanes="277_0 277_1 440_0 440_1 -465_0 -465_1" intLanes=":276_0_0 :276_0_1 :276_9_0 :276_3_0 :276_3_1 :276_5_0 :276_6_0 :276_7_0 :276_7_1" shape="1203.10,570.15 1206.19,557.72 1203.86,556.22 1202.90,554.82 1202.07,552.99 1201.38,550.73 1200.82,548.03 1188.20,550.19 1188.13,552.30 1187.72,552.98 1187.04,553.39 1186.11,553.55 1184.93,553.46 1182.77,566.08">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="278" type="priority" x="307.62" y="1101.18" incLanes="279_0 279_1" intLanes=":278_0_0" shape="307.62,1101.18 312.17,1096.68 307.62,1101.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="280" type="priority" x="0.00" y="1118.96" incLanes="469_0 469_1 281_0 281_1" intLanes=":280_0_0 :280_0_1 :280_2_0 :280_2_1" shape="4.63,1130.70 12.51,1120.62 7.53,1108.83 1.88,1111.79 -1.70,1115.02 -3.22,1118.53 -2.67,1122.32 -0.05,1126.37">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="282" type="priority" x="99.52" y="905.14" incLanes="283_0 283_1" intLanes=":282_0_0" shape="99.52,905.14 95.24,909.90 99.52,905.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="29" type="traffic_light" x="441.46" y="580.32" incLanes="30_0 30_1 -396_0 -396_1 -416_0 -416_1 73_0 73_1" intLanes=":29_0_0 :29_0_1 :29_16_0 :29_17_0 :29_4_0 :29_5_0 :29_5_1 :29_7_0 :29_8_0 :29_9_0 :29_9_1 :29_11_0 :29_12_0 :29_13_0 :29_14_0 :29_14_1" shape="451.64,571.24 439.63,566.80 438.28,568.50 437.29,568.76 436.08,568.61 434.65,568.06 433.01,567.12 425.99,577.82 427.32,579.34 427.32,580.15 426.87,581.00 425.97,581.87 424.62,582.77 431.10,593.81 433.00,593.13 433.64,593.30 434.09,593.79 434.33,594.62 434.37,595.79 447.16,596.35 447.38,590.90 447.59,586.84 447.95,583.50 448.64,580.24 449.81,576.37">
        <request index="0"  response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="2"  response="1110000000000000" foes="1110100011100000" cont="1"/>
        <request index="3"  response="1110000000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="1100011000000000" foes="1100011000000000" cont="0"/>
        <request index="5"  response="1100011000001111" foes="1100111000001111" cont="0"/>
        <request index="6"  response="1100011000001111" foes="1100111000001111" cont="0"/>
        <request index="7"  response="0010011000001100" foes="0010111000001100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="1110000000001000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000000001000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100111" foes="1110000011100111" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111010001100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111001111100" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111001111100" cont="0"/>
    </junction>
    <junction id="35" type="traffic_light" x="531.34" y="236.85" incLanes="-92_0 -92_1 -98_0 -98_1 -86_0 -86_1 36_0 36_1" intLanes=":35_0_0 :35_1_0 :35_2_0 :35_2_1 :35_4_0 :35_4_1 :35_16_0 :35_17_0 :35_8_0 :35_9_0 :35_9_1 :35_11_0 :35_12_0 :35_13_0 :35_13_1 :35_15_0" shape="537.50,254.79 547.49,246.80 544.05,242.60 541.44,239.50 539.40,236.86 537.63,234.06 535.86,230.48 533.82,225.48 521.88,230.08 521.54,232.75 520.40,234.22 518.61,235.77 516.17,237.42 513.08,239.15 519.00,250.50 520.87,249.97 521.44,250.24 521.77,250.87 521.84,251.84 521.67,253.17 534.24,255.60 534.94,253.76 535.44,253.43 536.03,253.49 536.71,253.95">
        <request index="0"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1110100011000000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1110011111000000" cont="0"/>
        <request index="3"  response="0000000000000000" foes="1110011111000000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="1000011000000000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1000011000000000" cont="0"/>
        <request index="6"  response="0000000000001110" foes="1000111000001110" cont="1"/>
        <request index="7"  response="0000000000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000001100" foes="0110000000001100" cont="0"/>
        <request index="9"  response="0110000011111100" foes="1110000011111100" cont="0"/>
        <request index="10" response="0110000011111100" foes="1110000011111100" cont="0"/>
        <request index="11" response="0110000011000010" foes="1110000011000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000000010001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000000010001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="0"/>
    </junction>
    <junction id="380" type="traffic_light" x="169.62" y="1251.58" incLanes="-471_0 -471_1 381_0 381_1 -469_0 -469_1 -481_0 -481_1" intLanes=":380_0_0 :380_1_0 :380_1_1 :380_16_0 :380_4_0 :380_5_0 :380_5_1 :380_17_0 :380_8_0 :380_9_0 :380_9_1 :380_18_0 :380_12_0 :380_13_0 :380_13_1 :380_19_0" shape="177.11,1260.79 181.12,1248.64 179.23,1247.11 178.76,1245.82 178.61,1244.19 178.78,1242.21 179.27,1239.88 166.89,1236.66 165.98,1238.54 165.34,1238.95 164.59,1239.01 163.72,1238.71 162.73,1238.07 154.84,1248.15 156.81,1249.82 158.30,1251.41 159.32,1252.90 159.86,1254.30 159.94,1255.61 159.55,1256.83 170.83,1262.87 172.37,1261.07 173.35,1260.59 174.46,1260.38 175.71,1260.45">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="382" type="traffic_light" x="632.24" y="1491.48" incLanes="-495_0 -495_1 -485_0 -485_1 383_0 383_1 -487_0 -487_1" intLanes=":382_0_0 :382_1_0 :382_1_1 :382_16_0 :382_4_0 :382_5_0 :382_5_1 :382_17_0 :382_8_0 :382_9_0 :382_9_1 :382_18_0 :382_12_0 :382_13_0 :382_13_1 :382_19_0" shape="630.62,1506.23 642.70,1502.01 642.41,1499.93 642.71,1499.21 643.30,1498.72 644.19,1498.44 645.38,1498.38 645.87,1485.59 643.15,1485.33 640.82,1484.75 638.88,1483.87 637.34,1482.68 636.19,1481.18 635.43,1479.37 623.12,1482.89 623.30,1485.12 622.97,1485.99 622.37,1486.70 621.49,1487.24 620.32,1487.62 623.15,1500.10 626.17,1500.29 627.49,1501.08 628.66,1502.33 629.71,1504.05">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="388" type="traffic_light" x="710.08" y="1186.89" incLanes="-501_0 -501_1 -509_0 -509_1 -497_0 -497_1 -507_0 -507_1 389_0 389_1" intLanes=":388_0_0 :388_1_0 :388_1_1 :388_26_0 :388_27_0 :388_5_0 :388_6_0 :388_6_1 :388_28_0 :388_29_0 :388_10_0 :388_11_0 :388_12_0 :388_12_1 :388_14_0 :388_15_0 :388_16_0 :388_17_0 :388_17_1 :388_30_0 :388_20_0 :388_21_0 :388_21_1 :388_23_0 :388_23_1 :388_31_0" shape="705.64,1200.92 718.31,1199.09 718.89,1195.82 720.05,1194.66 721.78,1193.82 724.09,1193.31 726.98,1193.12 726.85,1180.32 724.89,1179.98 724.44,1179.54 724.35,1178.92 724.61,1178.12 725.22,1177.14 714.92,1169.54 713.51,1171.28 712.22,1172.50 711.06,1173.20 710.03,1173.38 709.13,1173.04 708.35,1172.17 697.53,1179.00 698.45,1180.79 698.85,1182.44 698.75,1183.95 698.14,1185.33 697.02,1186.58 695.38,1187.68 701.56,1198.89 703.57,1198.26 704.33,1198.43 704.93,1198.94 705.37,1199.76">
        <request index="0"  response="00000000000000000000000000" foes="00000000000011000011000000" cont="0"/>
        <request index="1"  response="10000000000000000000000000" foes="11111110000111000111000000" cont="0"/>
        <request index="2"  response="10000000000000000100000000" foes="11111110000111000111000000" cont="0"/>
        <request index="3"  response="10000001110000001100000000" foes="11111001110111001111000000" cont="1"/>
        <request index="4"  response="10000001100000001100000000" foes="11100001100000101111000000" cont="1"/>
        <request index="5"  response="00000001100000000000000000" foes="00000001100000100000000000" cont="0"/>
        <request index="6"  response="00000011100000000000011111" foes="10000011100011100000011111" cont="0"/>
        <request index="7"  response="00000011100000000000011111" foes="10000011100011100000011111" cont="0"/>
        <request index="8"  response="01111011100011000000011110" foes="01111011100111100000011110" cont="1"/>
        <request index="9"  response="01111000010011000000011000" foes="01111000010111100000011000" cont="1"/>
        <request index="10" response="01100000010000000000000000" foes="01100000010000000000000000" cont="0"/>
        <request index="11" response="01100001110000001111110000" foes="01100001110000001111110000" cont="0"/>
        <request index="12" response="10000011110000001111001111" foes="11100011110000001111001111" cont="0"/>
        <request index="13" response="10000011110000001111001111" foes="11100011110000001111001111" cont="0"/>
        <request index="14" response="00011011110000001100001110" foes="00011011110000001100001110" cont="0"/>
        <request index="15" response="00000000000000000000000000" foes="00011000000000000000000000" cont="0"/>
        <request index="16" response="00000000000000001000000000" foes="01111000000111111000001000" cont="0"/>
        <request index="17" response="00000000000000000100000000" foes="11111000000111100111111000" cont="0"/>
        <request index="18" response="10000000000000000100000000" foes="11111000000111100111111000" cont="0"/>
        <request index="19" response="10000000000000000100000110" foes="11111000000111000111000110" cont="1"/>
        <request index="20" response="00000000000000000000000110" foes="00000000000000000000000110" cont="0"/>
        <request index="21" response="00000011111000000000001110" foes="00000011111100001100001110" cont="0"/>
        <request index="22" response="00000011111000000000001110" foes="00000011111100001100001110" cont="0"/>
        <request index="23" response="00000011110011000000011110" foes="00000011110011111100011110" cont="0"/>
        <request index="24" response="00000011110011000000011110" foes="00000011110011111100011110" cont="0"/>
        <request index="25" response="00000011100011000011011110" foes="00000011100011000011011110" cont="1"/>
    </junction>
    <junction id="395" type="traffic_light" x="262.32" y="462.69" incLanes="-612_0 -612_1 396_0 396_1 431_0 431_1" intLanes=":395_0_0 :395_0_1 :395_8_0 :395_3_0 :395_4_0 :395_5_0 :395_6_0 :395_6_1" shape="257.66,480.63 270.40,479.37 270.55,477.40 270.94,476.94 271.53,476.81 272.34,477.03 273.35,477.59 280.37,466.89 276.65,464.34 273.56,462.02 271.12,459.92 269.32,458.04 268.16,456.39 267.65,454.96 254.99,456.83">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="4" type="traffic_light" x="593.58" y="739.72" incLanes="5_0 5_1 -18_0 -18_1 -20_0 -20_1" intLanes=":4_0_0 :4_0_1 :4_9_0 :4_3_0 :4_3_1 :4_5_0 :4_6_0 :4_7_0 :4_7_1" shape="601.70,734.02 589.32,730.76 587.59,733.26 585.95,734.45 583.78,735.61 581.09,736.72 577.88,737.79 581.59,750.04 583.64,749.83 584.28,750.15 584.68,750.76 584.82,751.65 584.71,752.82 597.30,755.10">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="415" type="traffic_light" x="283.08" y="673.19" incLanes="416_0 416_1 612_0 612_1 -646_0 -646_1 -614_0 -614_1" intLanes=":415_0_0 :415_0_1 :415_16_0 :415_17_0 :415_4_0 :415_5_0 :415_5_1 :415_7_0 :415_8_0 :415_9_0 :415_9_1 :415_11_0 :415_12_0 :415_13_0 :415_14_0 :415_14_1" shape="298.39,671.63 291.92,660.59 289.95,661.17 289.21,660.88 288.64,660.20 288.23,659.14 287.98,657.70 275.24,658.95 275.06,660.99 274.62,661.54 273.97,661.78 273.08,661.71 271.97,661.33 266.83,673.05 269.15,674.51 269.66,675.29 269.75,676.11 269.42,676.97 268.65,677.86 277.37,687.23 281.47,683.44 284.57,680.70 287.24,678.57 290.05,676.64 293.58,674.47">
        <request index="0"  response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="2"  response="1110000000000000" foes="1110100011100000" cont="1"/>
        <request index="3"  response="1110000000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="1100000000000000" foes="1100011000000000" cont="0"/>
        <request index="5"  response="1100000000001111" foes="1100111000001111" cont="0"/>
        <request index="6"  response="1100000000001111" foes="1100111000001111" cont="0"/>
        <request index="7"  response="0010000000001100" foes="0010111000001100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="9"  response="1110000011111000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011111000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100111" foes="1110000011100111" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000000000000000" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111010001100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000111001111100" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111001111100" cont="0"/>
    </junction>
    <junction id="419" type="priority" x="641.27" y="0.00" incLanes="420_0 420_1 430_0 430_1" intLanes=":419_0_0 :419_0_1 :419_2_0 :419_2_1" shape="636.91,7.21 649.07,3.20 647.72,0.07 645.95,-2.38 643.78,-4.16 641.20,-5.26 638.21,-5.67 634.81,-5.41">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="421" type="priority" x="839.47" y="260.45" incLanes="422_0 422_1" intLanes=":421_0_0" shape="839.47,260.45 842.88,255.04 839.47,260.45">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="428" type="priority" x="347.25" y="102.04" incLanes="429_0 429_1 432_0 432_1" intLanes=":428_0_0 :428_0_1 :428_2_0 :428_2_1" shape="351.80,106.72 344.84,95.98 343.30,97.02 342.80,97.45 342.35,97.94 341.87,98.58 341.26,99.46">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="435" type="priority" x="43.01" y="283.05" incLanes="436_0 436_1" intLanes=":435_0_0" shape="43.01,283.05 43.54,289.43 43.01,283.05">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="464" type="priority" x="1016.67" y="531.23" incLanes="465_0 465_1" intLanes=":464_0_0" shape="1016.67,531.23 1015.59,537.54 1016.67,531.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="470" type="priority" x="366.84" y="1316.73" incLanes="471_0 471_1" intLanes=":470_0_0" shape="366.84,1316.73 368.85,1310.65 366.84,1316.73">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="480" type="priority" x="113.88" y="1355.69" incLanes="481_0 481_1" intLanes=":480_0_0" shape="113.88,1355.69 119.52,1358.71 113.88,1355.69">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="484" type="priority" x="813.71" y="1498.39" incLanes="485_0 485_1" intLanes=":484_0_0" shape="813.71,1498.39 813.95,1491.99 813.71,1498.39">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="486" type="priority" x="527.26" y="1515.27" incLanes="487_0 487_1" intLanes=":486_0_0" shape="527.26,1515.27 528.67,1521.51 527.26,1515.27">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="494" type="priority" x="669.35" y="1597.60" incLanes="495_0 495_1" intLanes=":494_0_0" shape="669.35,1597.60 675.39,1595.49 669.35,1597.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="496" type="priority" x="851.35" y="995.27" incLanes="497_0 497_1" intLanes=":496_0_0" shape="851.35,995.27 846.20,991.47 851.35,995.27">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="500" type="priority" x="728.70" y="1316.02" incLanes="501_0 501_1" intLanes=":500_0_0" shape="728.70,1316.02 735.03,1315.11 728.70,1316.02">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="506" type="priority" x="632.42" y="1063.93" incLanes="507_0 507_1" intLanes=":506_0_0" shape="632.42,1063.93 627.01,1067.35 632.42,1063.93">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="508" type="priority" x="835.57" y="1185.59" incLanes="509_0 509_1" intLanes=":508_0_0" shape="835.57,1185.59 835.50,1179.19 835.57,1185.59">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="6" type="traffic_light" x="490.89" y="446.64" incLanes="7_0 7_1 -36_0 -36_1 -62_0 -62_1 -22_0 -22_1 -30_0 -30_1" intLanes=":6_0_0 :6_1_0 :6_1_1 :6_3_0 :6_3_1 :6_26_0 :6_6_0 :6_7_0 :6_7_1 :6_27_0 :6_28_0 :6_11_0 :6_12_0 :6_12_1 :6_29_0 :6_30_0 :6_16_0 :6_17_0 :6_18_0 :6_18_1 :6_20_0 :6_21_0 :6_22_0 :6_23_0 :6_23_1 :6_31_0" shape="498.11,457.06 503.51,445.45 500.82,442.51 500.14,440.08 499.92,437.02 500.14,433.31 500.81,428.98 488.24,426.55 487.57,428.37 487.11,428.68 486.56,428.58 485.93,428.09 485.21,427.19 474.69,434.48 475.91,436.41 476.67,438.00 476.96,439.25 476.79,440.16 476.15,440.73 475.05,440.97 475.65,453.75 478.76,454.02 479.72,454.49 480.27,455.18 480.41,456.09 480.15,457.23 492.16,461.67 492.97,459.79 493.85,458.36 494.81,457.37 495.84,456.82 496.94,456.72">
        <request index="0"  response="00000000000000000110000000" foes="00000000000000000110000000" cont="0"/>
        <request index="1"  response="11111000000000001110000000" foes="11111100001100001110000000" cont="0"/>
        <request index="2"  response="11111000000000001110000000" foes="11111100001100001110000000" cont="0"/>
        <request index="3"  response="11110011000000011110000000" foes="11110011111100011110000000" cont="0"/>
        <request index="4"  response="11110011000000011110000000" foes="11110011111100011110000000" cont="0"/>
        <request index="5"  response="11100011000011011110000000" foes="11100011000011011110000000" cont="1"/>
        <request index="6"  response="00000000000000000000000000" foes="00000011000011000000000000" cont="0"/>
        <request index="7"  response="00000000000000000000100000" foes="10000111000111000000111111" cont="0"/>
        <request index="8"  response="00000000000100000000100000" foes="10000111000111000000111111" cont="0"/>
        <request index="9"  response="01110000001100000000100000" foes="01110111001111000000111110" cont="1"/>
        <request index="10" response="01100000001100000000100000" foes="01100000101111000000111000" cont="1"/>
        <request index="11" response="01100000000000000000000000" foes="01100000100000000000000000" cont="0"/>
        <request index="12" response="11100000000000011111000000" foes="11100011100000011111100000" cont="0"/>
        <request index="13" response="11100000000000011111000000" foes="11100011100000011111100000" cont="0"/>
        <request index="14" response="11100011000000011110011110" foes="11100111100000011110011110" cont="1"/>
        <request index="15" response="00010011000000011000011110" foes="00010111100000011000011110" cont="1"/>
        <request index="16" response="00010000000000000000011000" foes="00010000000000000000011000" cont="0"/>
        <request index="17" response="01110000001111110000011000" foes="01110000001111110000011000" cont="0"/>
        <request index="18" response="11110000001111001111100000" foes="11110000001111001111111000" cont="0"/>
        <request index="19" response="11110000001111001111100000" foes="11110000001111001111111000" cont="0"/>
        <request index="20" response="11110000001100001110000110" foes="11110000001100001110000110" cont="0"/>
        <request index="21" response="00000000000000000000000000" foes="00000000000000000000000110" cont="0"/>
        <request index="22" response="00000000001000000000000000" foes="00000111111000001000011110" cont="0"/>
        <request index="23" response="00000000000100000000000000" foes="00000111100111111000111110" cont="0"/>
        <request index="24" response="00000000000100000000100000" foes="00000111100111111000111110" cont="0"/>
        <request index="25" response="00000000000100000110100000" foes="00000111000111000110111110" cont="1"/>
    </junction>
    <junction id="61" type="traffic_light" x="394.89" y="307.97" incLanes="62_0 62_1 86_0 86_1 -239_0 -239_1 -99_0 -99_1" intLanes=":61_0_0 :61_1_0 :61_1_1 :61_16_0 :61_4_0 :61_5_0 :61_5_1 :61_17_0 :61_8_0 :61_9_0 :61_9_1 :61_18_0 :61_12_0 :61_13_0 :61_13_1 :61_19_0" shape="397.10,322.40 407.62,315.12 406.16,312.23 406.00,311.04 406.23,310.01 406.84,309.14 407.83,308.44 401.91,297.09 398.33,298.83 395.50,299.85 393.00,300.24 390.44,300.08 387.42,299.47 383.52,298.49 380.38,310.90 382.28,311.81 382.71,312.45 382.80,313.22 382.54,314.12 381.94,315.14 392.37,322.56 393.98,321.01 394.78,320.80 395.56,320.96 396.33,321.49">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="613" type="priority" x="191.84" y="757.96" incLanes="614_0 614_1" intLanes=":613_0_0" shape="191.84,757.96 196.20,762.65 191.84,757.96">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="645" type="priority" x="59.54" y="575.06" incLanes="646_0 646_1" intLanes=":645_0_0" shape="59.54,575.06 56.97,580.92 59.54,575.06">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="65" type="traffic_light" x="836.15" y="288.64" incLanes="-107_0 -107_1 -101_0 -101_1 66_0 66_1" intLanes=":65_0_0 :65_1_0 :65_1_1 :65_3_0 :65_3_1 :65_8_0 :65_6_0 :65_7_0" shape="843.09,299.17 848.73,287.68 844.41,286.06 839.66,285.21 834.47,285.13 828.83,285.83 822.76,287.30 816.25,289.55 820.92,301.47 822.82,301.07 823.33,301.30 823.56,301.82 823.49,302.63 823.14,303.72 835.00,308.52 836.48,305.18 837.90,302.55 839.28,300.63 840.60,299.43 841.87,298.94">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="68" type="traffic_light" x="1166.31" y="714.31" incLanes="-132_0 -132_1 69_0 69_1 -130_0 -130_1" intLanes=":68_0_0 :68_0_1 :68_9_0 :68_3_0 :68_3_1 :68_5_0 :68_6_0 :68_7_0 :68_7_1" shape="1176.57,714.55 1168.82,704.36 1166.34,705.34 1164.84,705.36 1163.15,705.06 1161.29,704.45 1159.25,703.52 1153.43,714.91 1155.16,716.29 1155.54,717.11 1155.60,718.01 1155.35,718.99 1154.77,720.06 1165.40,727.17 1167.39,724.16 1168.89,721.92 1170.23,720.15 1171.74,718.53 1173.74,716.77">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="70" type="traffic_light" x="1080.94" y="841.94" incLanes="130_0 130_1 71_0 71_1 -133_0 -133_1" intLanes=":70_0_0 :70_0_1 :70_8_0 :70_3_0 :70_4_0 :70_5_0 :70_6_0 :70_6_1" shape="1095.90,831.09 1085.26,823.97 1083.89,825.40 1083.29,825.51 1082.75,825.23 1082.26,824.56 1081.83,823.48 1069.62,827.33 1070.18,829.44 1070.40,831.12 1070.27,832.40 1069.80,833.26 1068.99,833.70 1067.84,833.73 1066.15,846.42 1071.94,846.66 1077.41,845.78 1082.53,843.78 1087.32,840.67 1091.78,836.44">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="76" type="traffic_light" x="324.17" y="915.71" incLanes="-134_0 -134_1 77_0 77_1 -136_0 -136_1" intLanes=":76_0_0 :76_0_1 :76_2_0 :76_3_0 :76_4_0 :76_4_1 :76_6_0 :76_6_1 :76_9_0" shape="327.87,927.31 336.20,917.59 334.81,915.82 334.58,914.89 334.66,913.94 335.05,912.96 335.76,911.97 326.01,903.67 312.56,919.10 322.12,927.63 323.93,926.27 324.88,926.06 325.85,926.16 326.85,926.58">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="000110000" foes="000110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000100" cont="0"/>
        <request index="7" response="000000000" foes="000000100" cont="0"/>
        <request index="8" response="000110000" foes="000110100" cont="1"/>
    </junction>
    <junction id="8" type="traffic_light" x="782.66" y="420.74" incLanes="10_0 10_1 -66_0 -66_1 9_0 9_1" intLanes=":8_0_0 :8_1_0 :8_1_1 :8_3_0 :8_4_0 :8_4_1 :8_6_0 :8_6_1 :8_9_0" shape="779.00,436.07 791.58,433.73 790.81,430.32 790.06,427.72 789.51,425.55 789.34,423.41 789.71,420.92 790.80,417.70 778.93,412.90 777.46,416.03 776.00,418.14 774.41,419.62 772.54,420.89 770.23,422.34 767.33,424.39 775.09,434.57 776.94,433.65 777.66,433.73 778.24,434.16 778.69,434.94">
        <request index="0" response="000110000" foes="000110000" cont="0"/>
        <request index="1" response="111110000" foes="111110000" cont="0"/>
        <request index="2" response="111110000" foes="111110000" cont="0"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000000" foes="100000111" cont="0"/>
        <request index="5" response="000000000" foes="100000111" cont="0"/>
        <request index="6" response="000000000" foes="000000110" cont="0"/>
        <request index="7" response="000000000" foes="000000110" cont="0"/>
        <request index="8" response="000110000" foes="000110110" cont="1"/>
    </junction>
    <junction id="82" type="traffic_light" x="487.75" y="1055.93" incLanes="-140_0 -140_1 83_0 83_1 134_0 134_1" intLanes=":82_0_0 :82_0_1 :82_9_0 :82_3_0 :82_3_1 :82_5_0 :82_6_0 :82_7_0 :82_7_1" shape="484.13,1064.41 496.09,1059.85 495.29,1057.18 495.14,1055.12 495.53,1053.37 496.33,1051.63 497.43,1049.60 498.70,1046.99 487.00,1041.81 485.76,1043.55 485.02,1043.90 484.21,1043.90 483.32,1043.56 482.34,1042.87 474.01,1052.58 476.62,1054.71 478.65,1056.28 480.25,1057.67 481.59,1059.23 482.83,1061.36">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="91" type="traffic_light" x="635.53" y="367.07" incLanes="101_0 101_1 -214_0 -214_1 92_0 92_1" intLanes=":91_0_0 :91_0_1 :91_8_0 :91_3_0 :91_4_0 :91_5_0 :91_6_0 :91_6_1" shape="654.08,366.69 649.42,354.77 647.48,355.16 646.93,354.91 646.64,354.37 646.64,353.54 646.90,352.41 634.70,348.54 633.51,351.08 632.84,351.65 632.13,351.77 631.36,351.42 630.55,350.61 620.56,358.60 625.08,363.31 630.02,366.68 635.40,368.70 641.20,369.37 647.42,368.70">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="97" type="traffic_light" x="494.25" y="140.57" incLanes="98_0 98_1 -217_0 -217_1 -223_0 -223_1 -216_0 -216_1" intLanes=":97_0_0 :97_1_0 :97_1_1 :97_16_0 :97_4_0 :97_5_0 :97_5_1 :97_17_0 :97_8_0 :97_9_0 :97_9_1 :97_18_0 :97_12_0 :97_13_0 :97_13_1 :97_19_0" shape="493.67,156.87 505.61,152.27 505.25,150.26 505.52,149.62 506.09,149.21 506.96,149.05 508.13,149.13 510.03,136.47 506.65,135.86 503.81,135.13 501.50,134.29 499.74,133.32 498.51,132.23 497.82,131.03 485.67,135.08 485.61,138.14 484.88,140.00 483.67,142.07 481.99,144.36 479.85,146.86 489.30,155.49 490.99,154.33 491.74,154.36 492.44,154.79 493.08,155.63">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>

    <junction id=":1_16_0" type="internal" x="659.13" y="526.01" incLanes=":1_3_0 -7_0 -7_1" intLanes=":1_5_0 :1_5_1 :1_7_0 :1_8_0 :1_9_0 :1_9_1 :1_13_0 :1_13_1 :1_15_0"/>
    <junction id=":1_17_0" type="internal" x="658.80" y="516.67" incLanes=":1_7_0 -5_0 -5_1" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_9_0 :1_9_1 :1_11_0 :1_12_0 :1_13_0 :1_13_1"/>
    <junction id=":1_18_0" type="internal" x="646.92" y="518.28" incLanes=":1_11_0 -3_0 -3_1" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_5_0 :1_5_1 :1_7_0 :1_13_0 :1_13_1 :1_15_0"/>
    <junction id=":1_19_0" type="internal" x="648.95" y="526.75" incLanes=":1_15_0 -9_0 -9_1" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_4_0 :1_5_0 :1_5_1 :1_9_0 :1_9_1 :1_11_0"/>
    <junction id=":106_8_0" type="internal" x="1057.85" y="392.90" incLanes=":106_2_0 107_0 107_1" intLanes=":106_4_0 :106_6_0 :106_6_1"/>
    <junction id=":11_9_0" type="internal" x="844.03" y="698.11" incLanes=":11_5_0 -109_0 -109_1" intLanes=":11_1_0 :11_1_1 :11_8_0"/>
    <junction id=":131_25_0" type="internal" x="1329.17" y="600.11" incLanes=":131_4_0 -253_0 -253_1" intLanes=":131_6_0 :131_7_0 :131_7_1 :131_9_0 :131_10_0 :131_11_0 :131_11_1 :131_16_0 :131_16_1 :131_18_0 :131_22_0 :131_22_1 :131_24_0"/>
    <junction id=":131_26_0" type="internal" x="1332.11" y="592.83" incLanes=":131_9_0 -277_0 -277_1" intLanes=":131_2_0 :131_2_1 :131_4_0 :131_11_0 :131_11_1 :131_13_0 :131_14_0 :131_15_0 :131_16_0 :131_16_1 :131_21_0 :131_22_0 :131_22_1"/>
    <junction id=":131_27_0" type="internal" x="1322.15" y="582.30" incLanes=":131_13_0 -255_0 -255_1" intLanes=":131_0_0 :131_1_0 :131_2_0 :131_2_1 :131_6_0 :131_7_0 :131_7_1 :131_9_0 :131_16_0 :131_16_1 :131_18_0 :131_19_0 :131_22_0 :131_22_1 :131_24_0"/>
    <junction id=":131_28_0" type="internal" x="1321.76" y="581.30" incLanes=":131_14_0 -255_0 -255_1" intLanes=":131_1_0 :131_2_0 :131_2_1 :131_7_0 :131_7_1 :131_9_0 :131_16_0 :131_16_1 :131_18_0 :131_19_0 :131_20_0 :131_21_0"/>
    <junction id=":131_29_0" type="internal" x="1313.56" y="589.80" incLanes=":131_18_0 -251_0 -251_1" intLanes=":131_2_0 :131_2_1 :131_4_0 :131_5_0 :131_6_0 :131_7_0 :131_7_1 :131_11_0 :131_11_1 :131_13_0 :131_14_0 :131_21_0 :131_22_0 :131_22_1 :131_24_0"/>
    <junction id=":131_30_0" type="internal" x="1310.67" y="589.27" incLanes=":131_19_0 -251_0 -251_1" intLanes=":131_0_0 :131_1_0 :131_6_0 :131_7_0 :131_7_1 :131_13_0 :131_14_0 :131_21_0 :131_22_0 :131_22_1 :131_24_0"/>
    <junction id=":135_25_0" type="internal" x="235.41" y="1029.71" incLanes=":135_4_0 -283_0 -283_1" intLanes=":135_6_0 :135_7_0 :135_7_1 :135_9_0 :135_10_0 :135_11_0 :135_11_1 :135_16_0 :135_16_1 :135_18_0 :135_22_0 :135_22_1 :135_24_0"/>
    <junction id=":135_26_0" type="internal" x="233.20" y="1018.61" incLanes=":135_9_0 -281_0 -281_1" intLanes=":135_2_0 :135_2_1 :135_4_0 :135_11_0 :135_11_1 :135_13_0 :135_14_0 :135_15_0 :135_16_0 :135_16_1 :135_21_0 :135_22_0 :135_22_1"/>
    <junction id=":135_27_0" type="internal" x="224.06" y="1016.38" incLanes=":135_13_0 -279_0 -279_1" intLanes=":135_0_0 :135_1_0 :135_2_0 :135_2_1 :135_6_0 :135_7_0 :135_7_1 :135_9_0 :135_16_0 :135_16_1 :135_18_0 :135_19_0 :135_22_0 :135_22_1 :135_24_0"/>
    <junction id=":135_28_0" type="internal" x="223.27" y="1015.62" incLanes=":135_14_0 -279_0 -279_1" intLanes=":135_1_0 :135_2_0 :135_2_1 :135_7_0 :135_7_1 :135_9_0 :135_16_0 :135_16_1 :135_18_0 :135_19_0 :135_20_0 :135_21_0"/>
    <junction id=":135_29_0" type="internal" x="218.25" y="1025.65" incLanes=":135_18_0 136_0 136_1" intLanes=":135_2_0 :135_2_1 :135_4_0 :135_5_0 :135_6_0 :135_7_0 :135_7_1 :135_11_0 :135_11_1 :135_13_0 :135_14_0 :135_21_0 :135_22_0 :135_22_1 :135_24_0"/>
    <junction id=":135_30_0" type="internal" x="216.09" y="1026.63" incLanes=":135_19_0 136_0 136_1" intLanes=":135_0_0 :135_1_0 :135_6_0 :135_7_0 :135_7_1 :135_13_0 :135_14_0 :135_21_0 :135_22_0 :135_22_1 :135_24_0"/>
    <junction id=":139_9_0" type="internal" x="568.12" y="1271.21" incLanes=":139_2_0 140_0 140_1" intLanes=":139_5_0 :139_7_0 :139_7_1"/>
    <junction id=":15_9_0" type="internal" x="1012.71" y="636.38" incLanes=":15_8_0 -69_0 -69_1" intLanes=":15_2_0 :15_4_0 :15_4_1"/>
    <junction id=":17_16_0" type="internal" x="443.29" y="786.28" incLanes=":17_7_0 -77_0 -77_1" intLanes=":17_1_0 :17_1_1 :17_3_0 :17_9_0 :17_10_0 :17_10_1 :17_12_0 :17_13_0 :17_13_1"/>
    <junction id=":17_17_0" type="internal" x="429.00" y="791.84" incLanes=":17_15_0 18_0 18_1" intLanes=":17_1_0 :17_1_1 :17_3_0 :17_4_0 :17_5_0 :17_5_1 :17_9_0 :17_10_0 :17_10_1"/>
    <junction id=":19_8_0" type="internal" x="572.32" y="862.16" incLanes=":19_2_0 -83_0 -83_1" intLanes=":19_4_0 :19_6_0 :19_6_1"/>
    <junction id=":2_16_0" type="internal" x="817.23" y="606.94" incLanes=":2_3_0 -10_0 -10_1" intLanes=":2_5_0 :2_5_1 :2_7_0 :2_8_0 :2_9_0 :2_9_1 :2_13_0 :2_13_1 :2_15_0"/>
    <junction id=":2_17_0" type="internal" x="823.27" y="601.71" incLanes=":2_7_0 3_0 3_1" intLanes=":2_1_0 :2_1_1 :2_3_0 :2_9_0 :2_9_1 :2_11_0 :2_12_0 :2_13_0 :2_13_1"/>
    <junction id=":2_18_0" type="internal" x="814.71" y="587.41" incLanes=":2_11_0 -12_0 -12_1" intLanes=":2_0_0 :2_1_0 :2_1_1 :2_5_0 :2_5_1 :2_7_0 :2_13_0 :2_13_1 :2_15_0"/>
    <junction id=":2_19_0" type="internal" x="806.95" y="594.21" incLanes=":2_15_0 -16_0 -16_1" intLanes=":2_1_0 :2_1_1 :2_3_0 :2_4_0 :2_5_0 :2_5_1 :2_9_0 :2_9_1 :2_11_0"/>
    <junction id=":213_16_0" type="internal" x="703.19" y="175.94" incLanes=":213_3_0 217_0 217_1" intLanes=":213_5_0 :213_5_1 :213_7_0 :213_8_0 :213_9_0 :213_9_1 :213_13_0 :213_13_1 :213_15_0"/>
    <junction id=":213_17_0" type="internal" x="696.03" y="163.73" incLanes=":213_7_0 214_0 214_1" intLanes=":213_1_0 :213_1_1 :213_3_0 :213_9_0 :213_9_1 :213_11_0 :213_12_0 :213_13_0 :213_13_1"/>
    <junction id=":213_18_0" type="internal" x="690.45" y="169.31" incLanes=":213_11_0 -422_0 -422_1" intLanes=":213_0_0 :213_1_0 :213_1_1 :213_5_0 :213_5_1 :213_7_0 :213_13_0 :213_13_1 :213_15_0"/>
    <junction id=":213_19_0" type="internal" x="693.95" y="179.44" incLanes=":213_15_0 -420_0 -420_1" intLanes=":213_1_0 :213_1_1 :213_3_0 :213_4_0 :213_5_0 :213_5_1 :213_9_0 :213_9_1 :213_11_0"/>
    <junction id=":222_8_0" type="internal" x="451.74" y="33.50" incLanes=":222_7_0 -430_0 -430_1" intLanes=":222_1_0 :222_3_0 :222_3_1"/>
    <junction id=":238_16_0" type="internal" x="233.80" y="274.12" incLanes=":238_3_0 -432_0 -432_1" intLanes=":238_5_0 :238_5_1 :238_7_0 :238_8_0 :238_9_0 :238_9_1 :238_13_0 :238_13_1 :238_15_0"/>
    <junction id=":238_17_0" type="internal" x="241.73" y="270.17" incLanes=":238_7_0 -436_0 -436_1" intLanes=":238_1_0 :238_1_1 :238_3_0 :238_9_0 :238_9_1 :238_11_0 :238_12_0 :238_13_0 :238_13_1"/>
    <junction id=":238_18_0" type="internal" x="239.47" y="260.58" incLanes=":238_11_0 -431_0 -431_1" intLanes=":238_0_0 :238_1_0 :238_1_1 :238_5_0 :238_5_1 :238_7_0 :238_13_0 :238_13_1 :238_15_0"/>
    <junction id=":238_19_0" type="internal" x="228.11" y="266.83" incLanes=":238_15_0 239_0 239_1" intLanes=":238_1_0 :238_1_1 :238_3_0 :238_4_0 :238_5_0 :238_5_1 :238_9_0 :238_9_1 :238_11_0"/>
    <junction id=":246_16_0" type="internal" x="1164.41" y="379.77" incLanes=":246_3_0 437_0 437_1" intLanes=":246_5_0 :246_5_1 :246_7_0 :246_8_0 :246_8_1 :246_10_0 :246_13_0 :246_13_1 :246_15_0"/>
    <junction id=":246_17_0" type="internal" x="1158.20" y="362.65" incLanes=":246_11_0 -440_0 -440_1" intLanes=":246_0_0 :246_1_0 :246_1_1 :246_5_0 :246_5_1 :246_7_0 :246_13_0 :246_13_1 :246_15_0"/>
    <junction id=":246_18_0" type="internal" x="1155.52" y="369.93" incLanes=":246_15_0 -439_0 -439_1" intLanes=":246_1_0 :246_1_1 :246_3_0 :246_4_0 :246_5_0 :246_5_1 :246_10_0 :246_11_0"/>
    <junction id=":276_9_0" type="internal" x="1201.35" y="564.17" incLanes=":276_2_0 -465_0 -465_1" intLanes=":276_5_0 :276_7_0 :276_7_1"/>
    <junction id=":29_16_0" type="internal" x="445.04" y="573.85" incLanes=":29_2_0 73_0 73_1" intLanes=":29_5_0 :29_5_1 :29_7_0 :29_11_0 :29_12_0 :29_13_0 :29_14_0 :29_14_1"/>
    <junction id=":29_17_0" type="internal" x="445.45" y="572.52" incLanes=":29_3_0 73_0 73_1" intLanes=":29_5_0 :29_5_1 :29_7_0 :29_8_0 :29_9_0 :29_9_1 :29_13_0 :29_14_0 :29_14_1"/>
    <junction id=":35_16_0" type="internal" x="530.41" y="231.27" incLanes=":35_6_0 -92_0 -92_1" intLanes=":35_0_0 :35_1_0 :35_2_0 :35_2_1 :35_9_0 :35_9_1 :35_11_0 :35_15_0"/>
    <junction id=":35_17_0" type="internal" x="529.70" y="229.76" incLanes=":35_7_0 -92_0 -92_1" intLanes=":35_1_0 :35_2_0 :35_2_1 :35_9_0 :35_9_1 :35_11_0 :35_12_0 :35_13_0 :35_13_1"/>
    <junction id=":380_16_0" type="internal" x="174.40" y="1253.92" incLanes=":380_3_0 -469_0 -469_1" intLanes=":380_5_0 :380_5_1 :380_7_0 :380_8_0 :380_9_0 :380_9_1 :380_13_0 :380_13_1 :380_15_0"/>
    <junction id=":380_17_0" type="internal" x="172.64" y="1243.47" incLanes=":380_7_0 -481_0 -481_1" intLanes=":380_1_0 :380_1_1 :380_3_0 :380_9_0 :380_9_1 :380_11_0 :380_12_0 :380_13_0 :380_13_1"/>
    <junction id=":380_18_0" type="internal" x="164.50" y="1246.35" incLanes=":380_11_0 -471_0 -471_1" intLanes=":380_0_0 :380_1_0 :380_1_1 :380_5_0 :380_5_1 :380_7_0 :380_13_0 :380_13_1 :380_15_0"/>
    <junction id=":380_19_0" type="internal" x="166.25" y="1255.75" incLanes=":380_15_0 381_0 381_1" intLanes=":380_1_0 :380_1_1 :380_3_0 :380_4_0 :380_5_0 :380_5_1 :380_9_0 :380_9_1 :380_11_0"/>
    <junction id=":382_16_0" type="internal" x="633.93" y="1498.56" incLanes=":382_3_0 383_0 383_1" intLanes=":382_5_0 :382_5_1 :382_7_0 :382_8_0 :382_9_0 :382_9_1 :382_13_0 :382_13_1 :382_15_0"/>
    <junction id=":382_17_0" type="internal" x="639.67" y="1492.73" incLanes=":382_7_0 -487_0 -487_1" intLanes=":382_1_0 :382_1_1 :382_3_0 :382_9_0 :382_9_1 :382_11_0 :382_12_0 :382_13_0 :382_13_1"/>
    <junction id=":382_18_0" type="internal" x="631.37" y="1484.74" incLanes=":382_11_0 -495_0 -495_1" intLanes=":382_0_0 :382_1_0 :382_1_1 :382_5_0 :382_5_1 :382_7_0 :382_13_0 :382_13_1 :382_15_0"/>
    <junction id=":382_19_0" type="internal" x="626.39" y="1492.02" incLanes=":382_15_0 -485_0 -485_1" intLanes=":382_1_0 :382_1_1 :382_3_0 :382_4_0 :382_5_0 :382_5_1 :382_9_0 :382_9_1 :382_11_0"/>
    <junction id=":388_26_0" type="internal" x="710.32" y="1196.02" incLanes=":388_3_0 -507_0 -507_1" intLanes=":388_6_0 :388_6_1 :388_8_0 :388_9_0 :388_12_0 :388_12_1 :388_14_0 :388_15_0 :388_16_0 :388_17_0 :388_17_1 :388_21_0 :388_21_1 :388_23_0 :388_23_1 :388_25_0"/>
    <junction id=":388_27_0" type="internal" x="710.50" y="1196.95" incLanes=":388_4_0 -507_0 -507_1" intLanes=":388_6_0 :388_6_1 :388_8_0 :388_9_0 :388_10_0 :388_11_0 :388_16_0 :388_17_0 :388_17_1 :388_23_0 :388_23_1 :388_25_0"/>
    <junction id=":388_28_0" type="internal" x="721.80" y="1187.90" incLanes=":388_8_0 389_0 389_1" intLanes=":388_1_0 :388_1_1 :388_3_0 :388_4_0 :388_11_0 :388_12_0 :388_12_1 :388_14_0 :388_17_0 :388_17_1 :388_19_0 :388_20_0 :388_21_0 :388_21_1 :388_23_0 :388_23_1"/>
    <junction id=":388_29_0" type="internal" x="724.19" y="1187.74" incLanes=":388_9_0 389_0 389_1" intLanes=":388_3_0 :388_4_0 :388_11_0 :388_12_0 :388_12_1 :388_14_0 :388_15_0 :388_16_0 :388_21_0 :388_21_1 :388_23_0 :388_23_1"/>
    <junction id=":388_30_0" type="internal" x="706.94" y="1180.64" incLanes=":388_19_0 -501_0 -501_1" intLanes=":388_0_0 :388_1_0 :388_1_1 :388_6_0 :388_6_1 :388_8_0 :388_12_0 :388_12_1 :388_14_0 :388_21_0 :388_21_1 :388_23_0 :388_23_1 :388_25_0"/>
    <junction id=":388_31_0" type="internal" x="704.14" y="1189.60" incLanes=":388_25_0 -509_0 -509_1" intLanes=":388_1_0 :388_1_1 :388_3_0 :388_4_0 :388_5_0 :388_6_0 :388_6_1 :388_11_0 :388_12_0 :388_12_1 :388_17_0 :388_17_1 :388_19_0"/>
    <junction id=":395_8_0" type="internal" x="262.82" y="477.11" incLanes=":395_2_0 431_0 431_1" intLanes=":395_4_0 :395_6_0 :395_6_1"/>
    <junction id=":4_9_0" type="internal" x="595.75" y="735.50" incLanes=":4_2_0 -20_0 -20_1" intLanes=":4_5_0 :4_7_0 :4_7_1"/>
    <junction id=":415_16_0" type="internal" x="291.18" y="669.61" incLanes=":415_2_0 -614_0 -614_1" intLanes=":415_5_0 :415_5_1 :415_7_0 :415_11_0 :415_12_0 :415_13_0 :415_14_0 :415_14_1"/>
    <junction id=":415_17_0" type="internal" x="292.03" y="669.08" incLanes=":415_3_0 -614_0 -614_1" intLanes=":415_5_0 :415_5_1 :415_7_0 :415_8_0 :415_9_0 :415_9_1 :415_13_0 :415_14_0 :415_14_1"/>
    <junction id=":6_26_0" type="internal" x="495.54" y="449.20" incLanes=":6_5_0 -62_0 -62_1" intLanes=":6_7_0 :6_7_1 :6_9_0 :6_10_0 :6_11_0 :6_12_0 :6_12_1 :6_17_0 :6_18_0 :6_18_1 :6_23_0 :6_23_1 :6_25_0"/>
    <junction id=":6_27_0" type="internal" x="493.92" y="435.09" incLanes=":6_9_0 -30_0 -30_1" intLanes=":6_1_0 :6_1_1 :6_3_0 :6_3_1 :6_5_0 :6_12_0 :6_12_1 :6_14_0 :6_15_0 :6_18_0 :6_18_1 :6_20_0 :6_21_0 :6_22_0 :6_23_0 :6_23_1"/>
    <junction id=":6_28_0" type="internal" x="494.77" y="430.91" incLanes=":6_10_0 -30_0 -30_1" intLanes=":6_3_0 :6_3_1 :6_5_0 :6_12_0 :6_12_1 :6_14_0 :6_15_0 :6_16_0 :6_17_0 :6_22_0 :6_23_0 :6_23_1"/>
    <junction id=":6_29_0" type="internal" x="484.66" y="435.77" incLanes=":6_14_0 7_0 7_1" intLanes=":6_0_0 :6_1_0 :6_1_1 :6_3_0 :6_3_1 :6_7_0 :6_7_1 :6_9_0 :6_10_0 :6_17_0 :6_18_0 :6_18_1 :6_20_0 :6_23_0 :6_23_1 :6_25_0"/>
    <junction id=":6_30_0" type="internal" x="483.06" y="433.60" incLanes=":6_15_0 7_0 7_1" intLanes=":6_1_0 :6_1_1 :6_3_0 :6_3_1 :6_9_0 :6_10_0 :6_17_0 :6_18_0 :6_18_1 :6_20_0 :6_21_0 :6_22_0"/>
    <junction id=":6_31_0" type="internal" x="486.79" y="454.70" incLanes=":6_25_0 -36_0 -36_1" intLanes=":6_1_0 :6_1_1 :6_3_0 :6_3_1 :6_5_0 :6_6_0 :6_7_0 :6_7_1 :6_12_0 :6_12_1 :6_14_0 :6_18_0 :6_18_1 :6_20_0"/>
    <junction id=":61_16_0" type="internal" x="399.38" y="316.48" incLanes=":61_3_0 -239_0 -239_1" intLanes=":61_5_0 :61_5_1 :61_7_0 :61_8_0 :61_9_0 :61_9_1 :61_13_0 :61_13_1 :61_15_0"/>
    <junction id=":61_17_0" type="internal" x="400.53" y="306.35" incLanes=":61_7_0 -99_0 -99_1" intLanes=":61_1_0 :61_1_1 :61_3_0 :61_9_0 :61_9_1 :61_11_0 :61_12_0 :61_13_0 :61_13_1"/>
    <junction id=":61_18_0" type="internal" x="388.43" y="305.63" incLanes=":61_11_0 62_0 62_1" intLanes=":61_0_0 :61_1_0 :61_1_1 :61_5_0 :61_5_1 :61_7_0 :61_13_0 :61_13_1 :61_15_0"/>
    <junction id=":61_19_0" type="internal" x="389.97" y="313.55" incLanes=":61_15_0 86_0 86_1" intLanes=":61_1_0 :61_1_1 :61_3_0 :61_4_0 :61_5_0 :61_5_1 :61_9_0 :61_9_1 :61_11_0"/>
    <junction id=":65_8_0" type="internal" x="821.79" y="293.52" incLanes=":65_5_0 -107_0 -107_1" intLanes=":65_1_0 :65_1_1 :65_7_0"/>
    <junction id=":68_9_0" type="internal" x="1170.20" y="712.58" incLanes=":68_2_0 -130_0 -130_1" intLanes=":68_5_0 :68_7_0 :68_7_1"/>
    <junction id=":70_8_0" type="internal" x="1087.92" y="832.19" incLanes=":70_2_0 -133_0 -133_1" intLanes=":70_4_0 :70_6_0 :70_6_1"/>
    <junction id=":76_9_0" type="internal" x="319.68" y="919.33" incLanes=":76_8_0 77_0 77_1" intLanes=":76_2_0 :76_4_0 :76_4_1"/>
    <junction id=":8_9_0" type="internal" x="776.17" y="424.84" incLanes=":8_8_0 -66_0 -66_1" intLanes=":8_1_0 :8_1_1 :8_4_0 :8_4_1"/>
    <junction id=":82_9_0" type="internal" x="487.29" y="1057.98" incLanes=":82_2_0 134_0 134_1" intLanes=":82_5_0 :82_7_0 :82_7_1"/>
    <junction id=":91_8_0" type="internal" x="646.18" y="363.14" incLanes=":91_2_0 92_0 92_1" intLanes=":91_4_0 :91_6_0 :91_6_1"/>
    <junction id=":97_16_0" type="internal" x="496.74" y="149.26" incLanes=":97_3_0 -223_0 -223_1" intLanes=":97_5_0 :97_5_1 :97_7_0 :97_8_0 :97_9_0 :97_9_1 :97_13_0 :97_13_1 :97_15_0"/>
    <junction id=":97_17_0" type="internal" x="504.92" y="143.51" incLanes=":97_7_0 -216_0 -216_1" intLanes=":97_1_0 :97_1_1 :97_3_0 :97_9_0 :97_9_1 :97_11_0 :97_12_0 :97_13_0 :97_13_1"/>
    <junction id=":97_18_0" type="internal" x="493.70" y="135.82" incLanes=":97_11_0 98_0 98_1" intLanes=":97_0_0 :97_1_0 :97_1_1 :97_5_0 :97_5_1 :97_7_0 :97_13_0 :97_13_1 :97_15_0"/>
    <junction id=":97_19_0" type="internal" x="489.97" y="145.44" incLanes=":97_15_0 -217_0 -217_1" intLanes=":97_1_0 :97_1_1 :97_3_0 :97_4_0 :97_5_0 :97_5_1 :97_9_0 :97_9_1 :97_11_0"/>

    <connection from="-10" to="16" fromLane="0" toLane="0" via=":2_8_0" tl="2" linkIndex="8" dir="r" state="O"/>
    <connection from="-10" to="12" fromLane="0" toLane="0" via=":2_9_0" tl="2" linkIndex="9" dir="s" state="O"/>
    <connection from="-10" to="12" fromLane="1" toLane="1" via=":2_9_1" tl="2" linkIndex="10" dir="s" state="O"/>
    <connection from="-10" to="-3" fromLane="1" toLane="1" via=":2_11_0" tl="2" linkIndex="11" dir="l" state="o"/>
    <connection from="-101" to="107" fromLane="0" toLane="0" via=":65_3_0" tl="65" linkIndex="3" dir="L" state="O"/>
    <connection from="-101" to="107" fromLane="1" toLane="1" via=":65_3_1" tl="65" linkIndex="4" dir="L" state="O"/>
    <connection from="-101" to="-66" fromLane="1" toLane="1" via=":65_5_0" tl="65" linkIndex="5" dir="l" state="o"/>
    <connection from="-107" to="-66" fromLane="0" toLane="0" via=":65_0_0" tl="65" linkIndex="0" dir="r" state="O"/>
    <connection from="-107" to="101" fromLane="0" toLane="0" via=":65_1_0" tl="65" linkIndex="1" dir="R" state="O"/>
    <connection from="-107" to="101" fromLane="1" toLane="1" via=":65_1_1" tl="65" linkIndex="2" dir="R" state="O"/>
    <connection from="-109" to="129" fromLane="0" toLane="0" via=":11_0_0" tl="11" linkIndex="0" dir="r" state="O"/>
    <connection from="-109" to="-12" fromLane="0" toLane="0" via=":11_1_0" tl="11" linkIndex="1" dir="s" state="O"/>
    <connection from="-109" to="-12" fromLane="1" toLane="1" via=":11_1_1" tl="11" linkIndex="2" dir="s" state="O"/>
    <connection from="-12" to="-3" fromLane="0" toLane="0" via=":2_0_0" tl="2" linkIndex="0" dir="r" state="O"/>
    <connection from="-12" to="10" fromLane="0" toLane="0" via=":2_1_0" tl="2" linkIndex="1" dir="s" state="O"/>
    <connection from="-12" to="10" fromLane="1" toLane="1" via=":2_1_1" tl="2" linkIndex="2" dir="s" state="O"/>
    <connection from="-12" to="16" fromLane="1" toLane="1" via=":2_3_0" tl="2" linkIndex="3" dir="l" state="o"/>
    <connection from="-129" to="-12" fromLane="0" toLane="0" via=":11_6_0" tl="11" linkIndex="6" dir="r" state="o"/>
    <connection from="-129" to="-12" fromLane="1" toLane="1" via=":11_6_1" tl="11" linkIndex="7" dir="r" state="o"/>
    <connection from="-129" to="109" fromLane="1" toLane="1" via=":11_8_0" tl="11" linkIndex="8" dir="l" state="o"/>
    <connection from="-130" to="-69" fromLane="0" toLane="0" via=":68_6_0" tl="68" linkIndex="6" dir="r" state="O"/>
    <connection from="-130" to="132" fromLane="0" toLane="0" via=":68_7_0" tl="68" linkIndex="7" dir="s" state="O"/>
    <connection from="-130" to="132" fromLane="1" toLane="1" via=":68_7_1" tl="68" linkIndex="8" dir="s" state="O"/>
    <connection from="-132" to="130" fromLane="0" toLane="0" via=":68_0_0" tl="68" linkIndex="0" dir="s" state="O"/>
    <connection from="-132" to="130" fromLane="1" toLane="1" via=":68_0_1" tl="68" linkIndex="1" dir="s" state="O"/>
    <connection from="-132" to="-69" fromLane="1" toLane="1" via=":68_2_0" tl="68" linkIndex="2" dir="l" state="o"/>
    <connection from="-133" to="-71" fromLane="0" toLane="0" via=":70_5_0" tl="70" linkIndex="5" dir="r" state="O"/>
    <connection from="-133" to="-130" fromLane="0" toLane="0" via=":70_6_0" tl="70" linkIndex="6" dir="R" state="O"/>
    <connection from="-133" to="-130" fromLane="1" toLane="1" via=":70_6_1" tl="70" linkIndex="7" dir="R" state="O"/>
    <connection from="-134" to="136" fromLane="0" toLane="0" via=":76_0_0" tl="76" linkIndex="0" dir="r" state="o"/>
    <connection from="-134" to="136" fromLane="1" toLane="1" via=":76_0_1" tl="76" linkIndex="1" dir="r" state="o"/>
    <connection from="-134" to="-77" fromLane="1" toLane="1" via=":76_2_0" tl="76" linkIndex="2" dir="l" state="o"/>
    <connection from="-136" to="-77" fromLane="0" toLane="0" via=":76_6_0" tl="76" linkIndex="6" dir="s" state="O"/>
    <connection from="-136" to="-77" fromLane="1" toLane="1" via=":76_6_1" tl="76" linkIndex="7" dir="s" state="O"/>
    <connection from="-136" to="134" fromLane="1" toLane="1" via=":76_8_0" tl="76" linkIndex="8" dir="l" state="o"/>
    <connection from="-140" to="-134" fromLane="0" toLane="0" via=":82_0_0" tl="82" linkIndex="0" dir="s" state="O"/>
    <connection from="-140" to="-134" fromLane="1" toLane="1" via=":82_0_1" tl="82" linkIndex="1" dir="s" state="O"/>
    <connection from="-140" to="-83" fromLane="1" toLane="1" via=":82_2_0" tl="82" linkIndex="2" dir="l" state="o"/>
    <connection from="-16" to="12" fromLane="0" toLane="0" via=":2_4_0" tl="2" linkIndex="4" dir="r" state="o"/>
    <connection from="-16" to="-3" fromLane="0" toLane="0" via=":2_5_0" tl="2" linkIndex="5" dir="s" state="o"/>
    <connection from="-16" to="-3" fromLane="1" toLane="1" via=":2_5_1" tl="2" linkIndex="6" dir="s" state="o"/>
    <connection from="-16" to="10" fromLane="1" toLane="1" via=":2_7_0" tl="2" linkIndex="7" dir="l" state="o"/>
    <connection from="-18" to="-5" fromLane="0" toLane="0" via=":4_3_0" tl="4" linkIndex="3" dir="r" state="o"/>
    <connection from="-18" to="-5" fromLane="1" toLane="1" via=":4_3_1" tl="4" linkIndex="4" dir="r" state="o"/>
    <connection from="-18" to="20" fromLane="1" toLane="1" via=":4_5_0" tl="4" linkIndex="5" dir="l" state="o"/>
    <connection from="-20" to="18" fromLane="0" toLane="0" via=":4_6_0" tl="4" linkIndex="6" dir="r" state="O"/>
    <connection from="-20" to="-5" fromLane="0" toLane="0" via=":4_7_0" tl="4" linkIndex="7" dir="s" state="O"/>
    <connection from="-20" to="-5" fromLane="1" toLane="1" via=":4_7_1" tl="4" linkIndex="8" dir="s" state="O"/>
    <connection from="-214" to="-101" fromLane="0" toLane="0" via=":91_3_0" tl="91" linkIndex="3" dir="r" state="o"/>
    <connection from="-214" to="-92" fromLane="1" toLane="1" via=":91_4_0" tl="91" linkIndex="4" dir="l" state="o"/>
    <connection from="-216" to="223" fromLane="0" toLane="0" via=":97_12_0" tl="97" linkIndex="12" dir="r" state="o"/>
    <connection from="-216" to="217" fromLane="0" toLane="0" via=":97_13_0" tl="97" linkIndex="13" dir="L" state="o"/>
    <connection from="-216" to="217" fromLane="1" toLane="1" via=":97_13_1" tl="97" linkIndex="14" dir="L" state="o"/>
    <connection from="-216" to="-98" fromLane="1" toLane="1" via=":97_15_0" tl="97" linkIndex="15" dir="l" state="o"/>
    <connection from="-217" to="-98" fromLane="0" toLane="0" via=":97_4_0" tl="97" linkIndex="4" dir="r" state="o"/>
    <connection from="-217" to="216" fromLane="0" toLane="0" via=":97_5_0" tl="97" linkIndex="5" dir="R" state="o"/>
    <connection from="-217" to="216" fromLane="1" toLane="1" via=":97_5_1" tl="97" linkIndex="6" dir="R" state="o"/>
    <connection from="-217" to="223" fromLane="1" toLane="1" via=":97_7_0" tl="97" linkIndex="7" dir="l" state="o"/>
    <connection from="-22" to="62" fromLane="0" toLane="0" via=":6_16_0" tl="6" linkIndex="16" dir="r" state="o"/>
    <connection from="-22" to="36" fromLane="0" toLane="0" via=":6_17_0" tl="6" linkIndex="17" dir="R" state="o"/>
    <connection from="-22" to="-7" fromLane="0" toLane="0" via=":6_18_0" tl="6" linkIndex="18" dir="s" state="o"/>
    <connection from="-22" to="-7" fromLane="1" toLane="1" via=":6_18_1" tl="6" linkIndex="19" dir="s" state="o"/>
    <connection from="-22" to="30" fromLane="1" toLane="1" via=":6_20_0" tl="6" linkIndex="20" dir="l" state="o"/>
    <connection from="-223" to="217" fromLane="0" toLane="0" via=":97_8_0" tl="97" linkIndex="8" dir="r" state="O"/>
    <connection from="-223" to="-98" fromLane="0" toLane="0" via=":97_9_0" tl="97" linkIndex="9" dir="s" state="O"/>
    <connection from="-223" to="-98" fromLane="1" toLane="1" via=":97_9_1" tl="97" linkIndex="10" dir="s" state="O"/>
    <connection from="-223" to="216" fromLane="1" toLane="1" via=":97_11_0" tl="97" linkIndex="11" dir="l" state="o"/>
    <connection from="-239" to="-86" fromLane="0" toLane="0" via=":61_8_0" tl="61" linkIndex="8" dir="R" state="o"/>
    <connection from="-239" to="-62" fromLane="0" toLane="0" via=":61_9_0" tl="61" linkIndex="9" dir="s" state="o"/>
    <connection from="-239" to="-62" fromLane="1" toLane="1" via=":61_9_1" tl="61" linkIndex="10" dir="s" state="o"/>
    <connection from="-239" to="99" fromLane="1" toLane="1" via=":61_11_0" tl="61" linkIndex="11" dir="l" state="o"/>
    <connection from="-241" to="247" fromLane="0" toLane="0" via=":106_3_0" tl="106" linkIndex="3" dir="r" state="o"/>
    <connection from="-241" to="-107" fromLane="1" toLane="1" via=":106_4_0" tl="106" linkIndex="4" dir="l" state="o"/>
    <connection from="-247" to="-107" fromLane="0" toLane="0" via=":106_0_0" tl="106" linkIndex="0" dir="s" state="O"/>
    <connection from="-247" to="-107" fromLane="1" toLane="1" via=":106_0_1" tl="106" linkIndex="1" dir="s" state="O"/>
    <connection from="-247" to="241" fromLane="1" toLane="1" via=":106_2_0" tl="106" linkIndex="2" dir="l" state="o"/>
    <connection from="-251" to="255" fromLane="0" toLane="0" via=":131_5_0" tl="131" linkIndex="5" dir="r" state="o"/>
    <connection from="-251" to="-132" fromLane="0" toLane="0" via=":131_6_0" tl="131" linkIndex="6" dir="R" state="o"/>
    <connection from="-251" to="277" fromLane="0" toLane="0" via=":131_7_0" tl="131" linkIndex="7" dir="s" state="o"/>
    <connection from="-251" to="277" fromLane="1" toLane="1" via=":131_7_1" tl="131" linkIndex="8" dir="s" state="o"/>
    <connection from="-251" to="253" fromLane="1" toLane="1" via=":131_9_0" tl="131" linkIndex="9" dir="l" state="o"/>
    <connection from="-253" to="251" fromLane="0" toLane="0" via=":131_10_0" tl="131" linkIndex="10" dir="r" state="O"/>
    <connection from="-253" to="255" fromLane="0" toLane="0" via=":131_11_0" tl="131" linkIndex="11" dir="s" state="O"/>
    <connection from="-253" to="255" fromLane="1" toLane="1" via=":131_11_1" tl="131" linkIndex="12" dir="s" state="O"/>
    <connection from="-253" to="-132" fromLane="1" toLane="1" via=":131_13_0" tl="131" linkIndex="13" dir="L" state="o"/>
    <connection from="-253" to="277" fromLane="1" toLane="1" via=":131_14_0" tl="131" linkIndex="14" dir="l" state="o"/>
    <connection from="-255" to="-132" fromLane="0" toLane="0" via=":131_0_0" tl="131" linkIndex="0" dir="r" state="O"/>
    <connection from="-255" to="277" fromLane="0" toLane="0" via=":131_1_0" tl="131" linkIndex="1" dir="R" state="O"/>
    <connection from="-255" to="253" fromLane="0" toLane="0" via=":131_2_0" tl="131" linkIndex="2" dir="s" state="O"/>
    <connection from="-255" to="253" fromLane="1" toLane="1" via=":131_2_1" tl="131" linkIndex="3" dir="s" state="O"/>
    <connection from="-255" to="251" fromLane="1" toLane="1" via=":131_4_0" tl="131" linkIndex="4" dir="l" state="o"/>
    <connection from="-277" to="253" fromLane="0" toLane="0" via=":131_15_0" tl="131" linkIndex="15" dir="r" state="o"/>
    <connection from="-277" to="251" fromLane="0" toLane="0" via=":131_16_0" tl="131" linkIndex="16" dir="s" state="o"/>
    <connection from="-277" to="251" fromLane="1" toLane="1" via=":131_16_1" tl="131" linkIndex="17" dir="s" state="o"/>
    <connection from="-277" to="255" fromLane="1" toLane="1" via=":131_18_0" tl="131" linkIndex="18" dir="L" state="o"/>
    <connection from="-277" to="-132" fromLane="1" toLane="1" via=":131_19_0" tl="131" linkIndex="19" dir="l" state="o"/>
    <connection from="-279" to="381" fromLane="0" toLane="0" via=":135_0_0" tl="135" linkIndex="0" dir="r" state="O"/>
    <connection from="-279" to="281" fromLane="0" toLane="0" via=":135_1_0" tl="135" linkIndex="1" dir="R" state="O"/>
    <connection from="-279" to="283" fromLane="0" toLane="0" via=":135_2_0" tl="135" linkIndex="2" dir="s" state="O"/>
    <connection from="-279" to="283" fromLane="1" toLane="1" via=":135_2_1" tl="135" linkIndex="3" dir="s" state="O"/>
    <connection from="-279" to="-136" fromLane="1" toLane="1" via=":135_4_0" tl="135" linkIndex="4" dir="l" state="o"/>
    <connection from="-281" to="283" fromLane="0" toLane="0" via=":135_15_0" tl="135" linkIndex="15" dir="r" state="o"/>
    <connection from="-281" to="-136" fromLane="0" toLane="0" via=":135_16_0" tl="135" linkIndex="16" dir="s" state="o"/>
    <connection from="-281" to="-136" fromLane="1" toLane="1" via=":135_16_1" tl="135" linkIndex="17" dir="s" state="o"/>
    <connection from="-281" to="279" fromLane="1" toLane="1" via=":135_18_0" tl="135" linkIndex="18" dir="L" state="o"/>
    <connection from="-281" to="381" fromLane="1" toLane="1" via=":135_19_0" tl="135" linkIndex="19" dir="l" state="o"/>
    <connection from="-283" to="-136" fromLane="0" toLane="0" via=":135_10_0" tl="135" linkIndex="10" dir="r" state="O"/>
    <connection from="-283" to="279" fromLane="0" toLane="0" via=":135_11_0" tl="135" linkIndex="11" dir="s" state="O"/>
    <connection from="-283" to="279" fromLane="1" toLane="1" via=":135_11_1" tl="135" linkIndex="12" dir="s" state="O"/>
    <connection from="-283" to="381" fromLane="1" toLane="1" via=":135_13_0" tl="135" linkIndex="13" dir="L" state="o"/>
    <connection from="-283" to="281" fromLane="1" toLane="1" via=":135_14_0" tl="135" linkIndex="14" dir="l" state="o"/>
    <connection from="-3" to="5" fromLane="0" toLane="0" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="O"/>
    <connection from="-3" to="7" fromLane="0" toLane="0" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="O"/>
    <connection from="-3" to="7" fromLane="1" toLane="1" via=":1_1_1" tl="1" linkIndex="2" dir="s" state="O"/>
    <connection from="-3" to="9" fromLane="1" toLane="1" via=":1_3_0" tl="1" linkIndex="3" dir="l" state="o"/>
    <connection from="-30" to="22" fromLane="0" toLane="0" via=":6_21_0" tl="6" linkIndex="21" dir="r" state="O"/>
    <connection from="-30" to="62" fromLane="0" toLane="0" via=":6_22_0" tl="6" linkIndex="22" dir="R" state="O"/>
    <connection from="-30" to="36" fromLane="0" toLane="0" via=":6_23_0" tl="6" linkIndex="23" dir="s" state="O"/>
    <connection from="-30" to="36" fromLane="1" toLane="1" via=":6_23_1" tl="6" linkIndex="24" dir="s" state="O"/>
    <connection from="-30" to="-7" fromLane="1" toLane="1" via=":6_25_0" tl="6" linkIndex="25" dir="l" state="o"/>
    <connection from="-36" to="-7" fromLane="0" toLane="0" via=":6_6_0" tl="6" linkIndex="6" dir="r" state="O"/>
    <connection from="-36" to="30" fromLane="0" toLane="0" via=":6_7_0" tl="6" linkIndex="7" dir="s" state="O"/>
    <connection from="-36" to="30" fromLane="1" toLane="1" via=":6_7_1" tl="6" linkIndex="8" dir="s" state="O"/>
    <connection from="-36" to="22" fromLane="1" toLane="1" via=":6_9_0" tl="6" linkIndex="9" dir="L" state="o"/>
    <connection from="-36" to="62" fromLane="1" toLane="1" via=":6_10_0" tl="6" linkIndex="10" dir="l" state="o"/>
    <connection from="-381" to="281" fromLane="0" toLane="0" via=":135_20_0" tl="135" linkIndex="20" dir="r" state="o"/>
    <connection from="-381" to="283" fromLane="0" toLane="0" via=":135_21_0" tl="135" linkIndex="21" dir="R" state="o"/>
    <connection from="-381" to="-136" fromLane="0" toLane="0" via=":135_22_0" tl="135" linkIndex="22" dir="s" state="o"/>
    <connection from="-381" to="-136" fromLane="1" toLane="1" via=":135_22_1" tl="135" linkIndex="23" dir="s" state="o"/>
    <connection from="-381" to="279" fromLane="1" toLane="1" via=":135_24_0" tl="135" linkIndex="24" dir="l" state="o"/>
    <connection from="-383" to="-140" fromLane="0" toLane="0" via=":139_0_0" tl="139" linkIndex="0" dir="s" state="O"/>
    <connection from="-383" to="-140" fromLane="1" toLane="1" via=":139_0_1" tl="139" linkIndex="1" dir="s" state="O"/>
    <connection from="-383" to="389" fromLane="1" toLane="1" via=":139_2_0" tl="139" linkIndex="2" dir="l" state="o"/>
    <connection from="-389" to="383" fromLane="0" toLane="0" via=":139_3_0" tl="139" linkIndex="3" dir="r" state="o"/>
    <connection from="-389" to="383" fromLane="1" toLane="1" via=":139_3_1" tl="139" linkIndex="4" dir="r" state="o"/>
    <connection from="-389" to="-140" fromLane="1" toLane="1" via=":139_5_0" tl="139" linkIndex="5" dir="l" state="o"/>
    <connection from="-396" to="-30" fromLane="0" toLane="0" via=":29_4_0" tl="29" linkIndex="4" dir="r" state="o"/>
    <connection from="-396" to="-73" fromLane="0" toLane="0" via=":29_5_0" tl="29" linkIndex="5" dir="L" state="o"/>
    <connection from="-396" to="-73" fromLane="1" toLane="1" via=":29_5_1" tl="29" linkIndex="6" dir="L" state="o"/>
    <connection from="-396" to="416" fromLane="1" toLane="1" via=":29_7_0" tl="29" linkIndex="7" dir="l" state="o"/>
    <connection from="-416" to="396" fromLane="0" toLane="0" via=":29_8_0" tl="29" linkIndex="8" dir="r" state="O"/>
    <connection from="-416" to="-30" fromLane="0" toLane="0" via=":29_9_0" tl="29" linkIndex="9" dir="s" state="o"/>
    <connection from="-416" to="-30" fromLane="1" toLane="1" via=":29_9_1" tl="29" linkIndex="10" dir="s" state="o"/>
    <connection from="-416" to="-73" fromLane="1" toLane="1" via=":29_11_0" tl="29" linkIndex="11" dir="l" state="o"/>
    <connection from="-420" to="422" fromLane="0" toLane="0" via=":213_4_0" tl="213" linkIndex="4" dir="R" state="o"/>
    <connection from="-420" to="-214" fromLane="0" toLane="0" via=":213_5_0" tl="213" linkIndex="5" dir="s" state="o"/>
    <connection from="-420" to="-214" fromLane="1" toLane="1" via=":213_5_1" tl="213" linkIndex="6" dir="s" state="o"/>
    <connection from="-420" to="-217" fromLane="1" toLane="1" via=":213_7_0" tl="213" linkIndex="7" dir="l" state="o"/>
    <connection from="-422" to="-214" fromLane="0" toLane="0" via=":213_0_0" tl="213" linkIndex="0" dir="r" state="O"/>
    <connection from="-422" to="-217" fromLane="0" toLane="0" via=":213_1_0" tl="213" linkIndex="1" dir="s" state="O"/>
    <connection from="-422" to="-217" fromLane="1" toLane="1" via=":213_1_1" tl="213" linkIndex="2" dir="s" state="O"/>
    <connection from="-422" to="420" fromLane="1" toLane="1" via=":213_3_0" tl="213" linkIndex="3" dir="L" state="o"/>
    <connection from="-429" to="430" fromLane="0" toLane="0" via=":222_5_0" tl="222" linkIndex="5" dir="s" state="O"/>
    <connection from="-429" to="430" fromLane="1" toLane="1" via=":222_5_1" tl="222" linkIndex="6" dir="s" state="O"/>
    <connection from="-429" to="-223" fromLane="1" toLane="1" via=":222_7_0" tl="222" linkIndex="7" dir="l" state="o"/>
    <connection from="-430" to="-223" fromLane="0" toLane="0" via=":222_2_0" tl="222" linkIndex="2" dir="r" state="O"/>
    <connection from="-430" to="429" fromLane="0" toLane="0" via=":222_3_0" tl="222" linkIndex="3" dir="s" state="O"/>
    <connection from="-430" to="429" fromLane="1" toLane="1" via=":222_3_1" tl="222" linkIndex="4" dir="s" state="O"/>
    <connection from="-431" to="436" fromLane="0" toLane="0" via=":238_0_0" tl="238" linkIndex="0" dir="r" state="o"/>
    <connection from="-431" to="432" fromLane="0" toLane="0" via=":238_1_0" tl="238" linkIndex="1" dir="s" state="o"/>
    <connection from="-431" to="432" fromLane="1" toLane="1" via=":238_1_1" tl="238" linkIndex="2" dir="s" state="o"/>
    <connection from="-431" to="-239" fromLane="1" toLane="1" via=":238_3_0" tl="238" linkIndex="3" dir="l" state="o"/>
    <connection from="-432" to="-239" fromLane="0" toLane="0" via=":238_8_0" tl="238" linkIndex="8" dir="r" state="o"/>
    <connection from="-432" to="431" fromLane="0" toLane="0" via=":238_9_0" tl="238" linkIndex="9" dir="s" state="o"/>
    <connection from="-432" to="431" fromLane="1" toLane="1" via=":238_9_1" tl="238" linkIndex="10" dir="s" state="o"/>
    <connection from="-432" to="436" fromLane="1" toLane="1" via=":238_11_0" tl="238" linkIndex="11" dir="l" state="o"/>
    <connection from="-436" to="432" fromLane="0" toLane="0" via=":238_12_0" tl="238" linkIndex="12" dir="r" state="O"/>
    <connection from="-436" to="-239" fromLane="0" toLane="0" via=":238_13_0" tl="238" linkIndex="13" dir="s" state="O"/>
    <connection from="-436" to="-239" fromLane="1" toLane="1" via=":238_13_1" tl="238" linkIndex="14" dir="s" state="O"/>
    <connection from="-436" to="431" fromLane="1" toLane="1" via=":238_15_0" tl="238" linkIndex="15" dir="l" state="o"/>
    <connection from="-437" to="-241" fromLane="0" toLane="0" via=":240_0_0" dir="r" state="M"/>
    <connection from="-437" to="-241" fromLane="1" toLane="1" via=":240_0_1" dir="r" state="M"/>
    <connection from="-439" to="440" fromLane="0" toLane="0" via=":246_4_0" tl="246" linkIndex="4" dir="r" state="O"/>
    <connection from="-439" to="-247" fromLane="0" toLane="0" via=":246_5_0" tl="246" linkIndex="5" dir="R" state="O"/>
    <connection from="-439" to="-247" fromLane="1" toLane="1" via=":246_5_1" tl="246" linkIndex="6" dir="R" state="O"/>
    <connection from="-439" to="-437" fromLane="1" toLane="1" via=":246_7_0" tl="246" linkIndex="7" dir="s" state="o"/>
    <connection from="-440" to="-247" fromLane="0" toLane="0" via=":246_0_0" tl="246" linkIndex="0" dir="r" state="o"/>
    <connection from="-440" to="-437" fromLane="0" toLane="0" via=":246_1_0" tl="246" linkIndex="1" dir="s" state="o"/>
    <connection from="-440" to="-437" fromLane="1" toLane="1" via=":246_1_1" tl="246" linkIndex="2" dir="s" state="o"/>
    <connection from="-440" to="439" fromLane="1" toLane="1" via=":246_3_0" tl="246" linkIndex="3" dir="l" state="o"/>
    <connection from="-465" to="-440" fromLane="0" toLane="0" via=":276_6_0" tl="276" linkIndex="6" dir="r" state="O"/>
    <connection from="-465" to="-277" fromLane="0" toLane="0" via=":276_7_0" tl="276" linkIndex="7" dir="s" state="O"/>
    <connection from="-465" to="-277" fromLane="1" toLane="1" via=":276_7_1" tl="276" linkIndex="8" dir="s" state="O"/>
    <connection from="-469" to="-381" fromLane="0" toLane="0" via=":380_8_0" tl="380" linkIndex="8" dir="r" state="o"/>
    <connection from="-469" to="471" fromLane="0" toLane="0" via=":380_9_0" tl="380" linkIndex="9" dir="s" state="o"/>
    <connection from="-469" to="471" fromLane="1" toLane="1" via=":380_9_1" tl="380" linkIndex="10" dir="s" state="o"/>
    <connection from="-469" to="481" fromLane="1" toLane="1" via=":380_11_0" tl="380" linkIndex="11" dir="l" state="o"/>
    <connection from="-471" to="481" fromLane="0" toLane="0" via=":380_0_0" tl="380" linkIndex="0" dir="r" state="o"/>
    <connection from="-471" to="469" fromLane="0" toLane="0" via=":380_1_0" tl="380" linkIndex="1" dir="s" state="o"/>
    <connection from="-471" to="469" fromLane="1" toLane="1" via=":380_1_1" tl="380" linkIndex="2" dir="s" state="o"/>
    <connection from="-471" to="-381" fromLane="1" toLane="1" via=":380_3_0" tl="380" linkIndex="3" dir="l" state="o"/>
    <connection from="-481" to="469" fromLane="0" toLane="0" via=":380_12_0" tl="380" linkIndex="12" dir="r" state="O"/>
    <connection from="-481" to="-381" fromLane="0" toLane="0" via=":380_13_0" tl="380" linkIndex="13" dir="s" state="O"/>
    <connection from="-481" to="-381" fromLane="1" toLane="1" via=":380_13_1" tl="380" linkIndex="14" dir="s" state="O"/>
    <connection from="-481" to="471" fromLane="1" toLane="1" via=":380_15_0" tl="380" linkIndex="15" dir="l" state="o"/>
    <connection from="-485" to="495" fromLane="0" toLane="0" via=":382_4_0" tl="382" linkIndex="4" dir="r" state="o"/>
    <connection from="-485" to="487" fromLane="0" toLane="0" via=":382_5_0" tl="382" linkIndex="5" dir="s" state="o"/>
    <connection from="-485" to="487" fromLane="1" toLane="1" via=":382_5_1" tl="382" linkIndex="6" dir="s" state="o"/>
    <connection from="-485" to="-383" fromLane="1" toLane="1" via=":382_7_0" tl="382" linkIndex="7" dir="l" state="o"/>
    <connection from="-487" to="-383" fromLane="0" toLane="0" via=":382_12_0" tl="382" linkIndex="12" dir="r" state="o"/>
    <connection from="-487" to="485" fromLane="0" toLane="0" via=":382_13_0" tl="382" linkIndex="13" dir="s" state="o"/>
    <connection from="-487" to="485" fromLane="1" toLane="1" via=":382_13_1" tl="382" linkIndex="14" dir="s" state="o"/>
    <connection from="-487" to="495" fromLane="1" toLane="1" via=":382_15_0" tl="382" linkIndex="15" dir="l" state="o"/>
    <connection from="-495" to="487" fromLane="0" toLane="0" via=":382_0_0" tl="382" linkIndex="0" dir="r" state="O"/>
    <connection from="-495" to="-383" fromLane="0" toLane="0" via=":382_1_0" tl="382" linkIndex="1" dir="s" state="O"/>
    <connection from="-495" to="-383" fromLane="1" toLane="1" via=":382_1_1" tl="382" linkIndex="2" dir="s" state="O"/>
    <connection from="-495" to="485" fromLane="1" toLane="1" via=":382_3_0" tl="382" linkIndex="3" dir="l" state="o"/>
    <connection from="-497" to="509" fromLane="0" toLane="0" via=":388_10_0" tl="388" linkIndex="10" dir="r" state="o"/>
    <connection from="-497" to="501" fromLane="0" toLane="0" via=":388_11_0" tl="388" linkIndex="11" dir="R" state="o"/>
    <connection from="-497" to="-389" fromLane="0" toLane="0" via=":388_12_0" tl="388" linkIndex="12" dir="s" state="o"/>
    <connection from="-497" to="-389" fromLane="1" toLane="1" via=":388_12_1" tl="388" linkIndex="13" dir="s" state="o"/>
    <connection from="-497" to="507" fromLane="1" toLane="1" via=":388_14_0" tl="388" linkIndex="14" dir="l" state="o"/>
    <connection from="-5" to="7" fromLane="0" toLane="0" via=":1_12_0" tl="1" linkIndex="12" dir="r" state="o"/>
    <connection from="-5" to="9" fromLane="0" toLane="0" via=":1_13_0" tl="1" linkIndex="13" dir="s" state="o"/>
    <connection from="-5" to="9" fromLane="1" toLane="1" via=":1_13_1" tl="1" linkIndex="14" dir="s" state="o"/>
    <connection from="-5" to="3" fromLane="1" toLane="1" via=":1_15_0" tl="1" linkIndex="15" dir="l" state="o"/>
    <connection from="-501" to="-389" fromLane="0" toLane="0" via=":388_0_0" tl="388" linkIndex="0" dir="r" state="O"/>
    <connection from="-501" to="507" fromLane="0" toLane="0" via=":388_1_0" tl="388" linkIndex="1" dir="s" state="O"/>
    <connection from="-501" to="507" fromLane="1" toLane="1" via=":388_1_1" tl="388" linkIndex="2" dir="s" state="O"/>
    <connection from="-501" to="497" fromLane="1" toLane="1" via=":388_3_0" tl="388" linkIndex="3" dir="L" state="o"/>
    <connection from="-501" to="509" fromLane="1" toLane="1" via=":388_4_0" tl="388" linkIndex="4" dir="l" state="o"/>
    <connection from="-507" to="497" fromLane="0" toLane="0" via=":388_15_0" tl="388" linkIndex="15" dir="r" state="O"/>
    <connection from="-507" to="509" fromLane="0" toLane="0" via=":388_16_0" tl="388" linkIndex="16" dir="R" state="O"/>
    <connection from="-507" to="501" fromLane="0" toLane="0" via=":388_17_0" tl="388" linkIndex="17" dir="s" state="O"/>
    <connection from="-507" to="501" fromLane="1" toLane="1" via=":388_17_1" tl="388" linkIndex="18" dir="s" state="O"/>
    <connection from="-507" to="-389" fromLane="1" toLane="1" via=":388_19_0" tl="388" linkIndex="19" dir="l" state="o"/>
    <connection from="-509" to="501" fromLane="0" toLane="0" via=":388_5_0" tl="388" linkIndex="5" dir="r" state="o"/>
    <connection from="-509" to="-389" fromLane="0" toLane="0" via=":388_6_0" tl="388" linkIndex="6" dir="s" state="o"/>
    <connection from="-509" to="-389" fromLane="1" toLane="1" via=":388_6_1" tl="388" linkIndex="7" dir="s" state="o"/>
    <connection from="-509" to="507" fromLane="1" toLane="1" via=":388_8_0" tl="388" linkIndex="8" dir="L" state="o"/>
    <connection from="-509" to="497" fromLane="1" toLane="1" via=":388_9_0" tl="388" linkIndex="9" dir="l" state="o"/>
    <connection from="-612" to="-431" fromLane="0" toLane="0" via=":395_0_0" tl="395" linkIndex="0" dir="s" state="O"/>
    <connection from="-612" to="-431" fromLane="1" toLane="1" via=":395_0_1" tl="395" linkIndex="1" dir="s" state="O"/>
    <connection from="-612" to="-396" fromLane="1" toLane="1" via=":395_2_0" tl="395" linkIndex="2" dir="l" state="o"/>
    <connection from="-614" to="646" fromLane="0" toLane="0" via=":415_12_0" tl="415" linkIndex="12" dir="r" state="O"/>
    <connection from="-614" to="-612" fromLane="0" toLane="1" via=":415_13_0" tl="415" linkIndex="13" dir="R" state="O"/>
    <connection from="-614" to="-416" fromLane="0" toLane="0" via=":415_14_0" tl="415" linkIndex="14" dir="s" state="O"/>
    <connection from="-614" to="-416" fromLane="1" toLane="1" via=":415_14_1" tl="415" linkIndex="15" dir="s" state="O"/>
    <connection from="-62" to="36" fromLane="0" toLane="0" via=":6_11_0" tl="6" linkIndex="11" dir="r" state="o"/>
    <connection from="-62" to="-7" fromLane="0" toLane="0" via=":6_12_0" tl="6" linkIndex="12" dir="s" state="o"/>
    <connection from="-62" to="-7" fromLane="1" toLane="1" via=":6_12_1" tl="6" linkIndex="13" dir="s" state="o"/>
    <connection from="-62" to="30" fromLane="1" toLane="1" via=":6_14_0" tl="6" linkIndex="14" dir="L" state="o"/>
    <connection from="-62" to="22" fromLane="1" toLane="1" via=":6_15_0" tl="6" linkIndex="15" dir="l" state="o"/>
    <connection from="-646" to="-612" fromLane="0" toLane="0" via=":415_8_0" tl="415" linkIndex="8" dir="r" state="O"/>
    <connection from="-646" to="-416" fromLane="0" toLane="0" via=":415_9_0" tl="415" linkIndex="9" dir="R" state="o"/>
    <connection from="-646" to="-416" fromLane="1" toLane="1" via=":415_9_1" tl="415" linkIndex="10" dir="R" state="o"/>
    <connection from="-646" to="614" fromLane="1" toLane="1" via=":415_11_0" tl="415" linkIndex="11" dir="l" state="o"/>
    <connection from="-66" to="-10" fromLane="0" toLane="0" via=":8_3_0" tl="8" linkIndex="3" dir="R" state="O"/>
    <connection from="-66" to="-9" fromLane="0" toLane="0" via=":8_4_0" tl="8" linkIndex="4" dir="s" state="O"/>
    <connection from="-66" to="-9" fromLane="1" toLane="1" via=":8_4_1" tl="8" linkIndex="5" dir="s" state="O"/>
    <connection from="-69" to="71" fromLane="0" toLane="0" via=":15_3_0" tl="15" linkIndex="3" dir="r" state="O"/>
    <connection from="-69" to="-16" fromLane="0" toLane="0" via=":15_4_0" tl="15" linkIndex="4" dir="s" state="O"/>
    <connection from="-69" to="-16" fromLane="1" toLane="1" via=":15_4_1" tl="15" linkIndex="5" dir="s" state="O"/>
    <connection from="-7" to="9" fromLane="0" toLane="0" via=":1_8_0" tl="1" linkIndex="8" dir="r" state="O"/>
    <connection from="-7" to="3" fromLane="0" toLane="0" via=":1_9_0" tl="1" linkIndex="9" dir="s" state="O"/>
    <connection from="-7" to="3" fromLane="1" toLane="1" via=":1_9_1" tl="1" linkIndex="10" dir="s" state="O"/>
    <connection from="-7" to="5" fromLane="1" toLane="1" via=":1_11_0" tl="1" linkIndex="11" dir="l" state="o"/>
    <connection from="-71" to="-16" fromLane="0" toLane="0" via=":15_0_0" tl="15" linkIndex="0" dir="r" state="o"/>
    <connection from="-71" to="-16" fromLane="1" toLane="1" via=":15_0_1" tl="15" linkIndex="1" dir="r" state="o"/>
    <connection from="-71" to="69" fromLane="1" toLane="1" via=":15_2_0" tl="15" linkIndex="2" dir="l" state="o"/>
    <connection from="-72" to="77" fromLane="0" toLane="0" via=":17_0_0" tl="17" linkIndex="0" dir="r" state="o"/>
    <connection from="-72" to="73" fromLane="0" toLane="0" via=":17_1_0" tl="17" linkIndex="1" dir="L" state="o"/>
    <connection from="-72" to="73" fromLane="1" toLane="1" via=":17_1_1" tl="17" linkIndex="2" dir="L" state="o"/>
    <connection from="-72" to="-18" fromLane="1" toLane="1" via=":17_3_0" tl="17" linkIndex="3" dir="l" state="o"/>
    <connection from="-73" to="-18" fromLane="0" toLane="0" via=":17_8_0" tl="17" linkIndex="8" dir="r" state="o"/>
    <connection from="-73" to="72" fromLane="0" toLane="1" via=":17_9_0" tl="17" linkIndex="9" dir="R" state="o"/>
    <connection from="-73" to="77" fromLane="0" toLane="0" via=":17_10_0" tl="17" linkIndex="10" dir="s" state="o"/>
    <connection from="-73" to="77" fromLane="1" toLane="1" via=":17_10_1" tl="17" linkIndex="11" dir="s" state="o"/>
    <connection from="-77" to="73" fromLane="0" toLane="0" via=":17_12_0" tl="17" linkIndex="12" dir="R" state="O"/>
    <connection from="-77" to="-18" fromLane="0" toLane="0" via=":17_13_0" tl="17" linkIndex="13" dir="s" state="O"/>
    <connection from="-77" to="-18" fromLane="1" toLane="1" via=":17_13_1" tl="17" linkIndex="14" dir="s" state="O"/>
    <connection from="-77" to="72" fromLane="1" toLane="1" via=":17_15_0" tl="17" linkIndex="15" dir="l" state="o"/>
    <connection from="-83" to="-72" fromLane="0" toLane="0" via=":19_5_0" tl="19" linkIndex="5" dir="r" state="O"/>
    <connection from="-83" to="-20" fromLane="0" toLane="0" via=":19_6_0" tl="19" linkIndex="6" dir="s" state="O"/>
    <connection from="-83" to="-20" fromLane="1" toLane="1" via=":19_6_1" tl="19" linkIndex="7" dir="s" state="O"/>
    <connection from="-86" to="98" fromLane="0" toLane="0" via=":35_8_0" tl="35" linkIndex="8" dir="r" state="o"/>
    <connection from="-86" to="92" fromLane="0" toLane="0" via=":35_9_0" tl="35" linkIndex="9" dir="L" state="o"/>
    <connection from="-86" to="92" fromLane="1" toLane="1" via=":35_9_1" tl="35" linkIndex="10" dir="L" state="o"/>
    <connection from="-86" to="-36" fromLane="1" toLane="1" via=":35_11_0" tl="35" linkIndex="11" dir="l" state="o"/>
    <connection from="-9" to="3" fromLane="0" toLane="0" via=":1_4_0" tl="1" linkIndex="4" dir="r" state="o"/>
    <connection from="-9" to="5" fromLane="0" toLane="0" via=":1_5_0" tl="1" linkIndex="5" dir="s" state="o"/>
    <connection from="-9" to="5" fromLane="1" toLane="1" via=":1_5_1" tl="1" linkIndex="6" dir="s" state="o"/>
    <connection from="-9" to="7" fromLane="1" toLane="1" via=":1_7_0" tl="1" linkIndex="7" dir="l" state="o"/>
    <connection from="-92" to="-36" fromLane="0" toLane="0" via=":35_0_0" tl="35" linkIndex="0" dir="r" state="O"/>
    <connection from="-92" to="86" fromLane="0" toLane="1" via=":35_1_0" tl="35" linkIndex="1" dir="R" state="O"/>
    <connection from="-92" to="98" fromLane="0" toLane="0" via=":35_2_0" tl="35" linkIndex="2" dir="s" state="O"/>
    <connection from="-92" to="98" fromLane="1" toLane="1" via=":35_2_1" tl="35" linkIndex="3" dir="s" state="O"/>
    <connection from="-98" to="92" fromLane="0" toLane="0" via=":35_4_0" tl="35" linkIndex="4" dir="s" state="O"/>
    <connection from="-98" to="92" fromLane="1" toLane="1" via=":35_4_1" tl="35" linkIndex="5" dir="s" state="O"/>
    <connection from="-98" to="-36" fromLane="1" toLane="1" via=":35_6_0" tl="35" linkIndex="6" dir="L" state="o"/>
    <connection from="-98" to="86" fromLane="1" toLane="1" via=":35_7_0" tl="35" linkIndex="7" dir="l" state="o"/>
    <connection from="-99" to="239" fromLane="0" toLane="0" via=":61_12_0" tl="61" linkIndex="12" dir="r" state="O"/>
    <connection from="-99" to="-86" fromLane="0" toLane="0" via=":61_13_0" tl="61" linkIndex="13" dir="s" state="O"/>
    <connection from="-99" to="-86" fromLane="1" toLane="1" via=":61_13_1" tl="61" linkIndex="14" dir="s" state="O"/>
    <connection from="-99" to="-62" fromLane="1" toLane="1" via=":61_15_0" tl="61" linkIndex="15" dir="l" state="o"/>
    <connection from="10" to="-9" fromLane="0" toLane="0" via=":8_0_0" tl="8" linkIndex="0" dir="r" state="o"/>
    <connection from="10" to="66" fromLane="0" toLane="0" via=":8_1_0" tl="8" linkIndex="1" dir="s" state="o"/>
    <connection from="10" to="66" fromLane="1" toLane="1" via=":8_1_1" tl="8" linkIndex="2" dir="s" state="o"/>
    <connection from="101" to="-92" fromLane="0" toLane="0" via=":91_0_0" tl="91" linkIndex="0" dir="L" state="O"/>
    <connection from="101" to="-92" fromLane="1" toLane="1" via=":91_0_1" tl="91" linkIndex="1" dir="L" state="O"/>
    <connection from="101" to="214" fromLane="1" toLane="1" via=":91_2_0" tl="91" linkIndex="2" dir="l" state="o"/>
    <connection from="107" to="241" fromLane="0" toLane="0" via=":106_5_0" tl="106" linkIndex="5" dir="r" state="O"/>
    <connection from="107" to="247" fromLane="0" toLane="0" via=":106_6_0" tl="106" linkIndex="6" dir="s" state="O"/>
    <connection from="107" to="247" fromLane="1" toLane="1" via=":106_6_1" tl="106" linkIndex="7" dir="s" state="O"/>
    <connection from="109" to="-133" fromLane="0" toLane="0" via=":108_2_0" dir="r" state="M"/>
    <connection from="109" to="-133" fromLane="1" toLane="1" via=":108_2_1" dir="r" state="M"/>
    <connection from="12" to="109" fromLane="0" toLane="0" via=":11_3_0" tl="11" linkIndex="3" dir="s" state="O"/>
    <connection from="12" to="109" fromLane="1" toLane="1" via=":11_3_1" tl="11" linkIndex="4" dir="s" state="O"/>
    <connection from="12" to="129" fromLane="1" toLane="1" via=":11_5_0" tl="11" linkIndex="5" dir="l" state="o"/>
    <connection from="129" to="-129" fromLane="1" toLane="1" via=":128_0_0" dir="t" state="M"/>
    <connection from="130" to="133" fromLane="0" toLane="0" via=":70_0_0" tl="70" linkIndex="0" dir="L" state="O"/>
    <connection from="130" to="133" fromLane="1" toLane="1" via=":70_0_1" tl="70" linkIndex="1" dir="L" state="O"/>
    <connection from="130" to="-71" fromLane="1" toLane="1" via=":70_2_0" tl="70" linkIndex="2" dir="l" state="o"/>
    <connection from="132" to="277" fromLane="0" toLane="0" via=":131_20_0" tl="131" linkIndex="20" dir="r" state="o"/>
    <connection from="132" to="253" fromLane="0" toLane="0" via=":131_21_0" tl="131" linkIndex="21" dir="R" state="o"/>
    <connection from="132" to="251" fromLane="0" toLane="0" via=":131_22_0" tl="131" linkIndex="22" dir="s" state="o"/>
    <connection from="132" to="251" fromLane="1" toLane="1" via=":131_22_1" tl="131" linkIndex="23" dir="s" state="o"/>
    <connection from="132" to="255" fromLane="1" toLane="1" via=":131_24_0" tl="131" linkIndex="24" dir="l" state="o"/>
    <connection from="133" to="-109" fromLane="0" toLane="0" via=":108_0_0" dir="l" state="M"/>
    <connection from="133" to="-109" fromLane="1" toLane="1" via=":108_0_1" dir="l" state="M"/>
    <connection from="134" to="-83" fromLane="0" toLane="0" via=":82_6_0" tl="82" linkIndex="6" dir="r" state="O"/>
    <connection from="134" to="140" fromLane="0" toLane="0" via=":82_7_0" tl="82" linkIndex="7" dir="s" state="O"/>
    <connection from="134" to="140" fromLane="1" toLane="1" via=":82_7_1" tl="82" linkIndex="8" dir="s" state="O"/>
    <connection from="136" to="279" fromLane="0" toLane="0" via=":135_5_0" tl="135" linkIndex="5" dir="r" state="o"/>
    <connection from="136" to="381" fromLane="0" toLane="0" via=":135_6_0" tl="135" linkIndex="6" dir="R" state="o"/>
    <connection from="136" to="281" fromLane="0" toLane="0" via=":135_7_0" tl="135" linkIndex="7" dir="s" state="o"/>
    <connection from="136" to="281" fromLane="1" toLane="1" via=":135_7_1" tl="135" linkIndex="8" dir="s" state="o"/>
    <connection from="136" to="283" fromLane="1" toLane="1" via=":135_9_0" tl="135" linkIndex="9" dir="l" state="o"/>
    <connection from="140" to="389" fromLane="0" toLane="0" via=":139_6_0" tl="139" linkIndex="6" dir="r" state="O"/>
    <connection from="140" to="383" fromLane="0" toLane="0" via=":139_7_0" tl="139" linkIndex="7" dir="s" state="O"/>
    <connection from="140" to="383" fromLane="1" toLane="1" via=":139_7_1" tl="139" linkIndex="8" dir="s" state="O"/>
    <connection from="16" to="69" fromLane="0" toLane="0" via=":15_6_0" tl="15" linkIndex="6" dir="s" state="O"/>
    <connection from="16" to="69" fromLane="1" toLane="1" via=":15_6_1" tl="15" linkIndex="7" dir="s" state="O"/>
    <connection from="16" to="71" fromLane="1" toLane="1" via=":15_8_0" tl="15" linkIndex="8" dir="l" state="o"/>
    <connection from="18" to="72" fromLane="0" toLane="0" via=":17_4_0" tl="17" linkIndex="4" dir="r" state="O"/>
    <connection from="18" to="77" fromLane="0" toLane="0" via=":17_5_0" tl="17" linkIndex="5" dir="s" state="O"/>
    <connection from="18" to="77" fromLane="1" toLane="1" via=":17_5_1" tl="17" linkIndex="6" dir="s" state="O"/>
    <connection from="18" to="73" fromLane="1" toLane="1" via=":17_7_0" tl="17" linkIndex="7" dir="l" state="o"/>
    <connection from="20" to="83" fromLane="0" toLane="0" via=":19_0_0" tl="19" linkIndex="0" dir="s" state="O"/>
    <connection from="20" to="83" fromLane="1" toLane="1" via=":19_0_1" tl="19" linkIndex="1" dir="s" state="O"/>
    <connection from="20" to="-72" fromLane="1" toLane="1" via=":19_2_0" tl="19" linkIndex="2" dir="l" state="o"/>
    <connection from="214" to="-217" fromLane="0" toLane="0" via=":213_12_0" tl="213" linkIndex="12" dir="r" state="o"/>
    <connection from="214" to="420" fromLane="0" toLane="0" via=":213_13_0" tl="213" linkIndex="13" dir="s" state="o"/>
    <connection from="214" to="420" fromLane="1" toLane="1" via=":213_13_1" tl="213" linkIndex="14" dir="s" state="o"/>
    <connection from="214" to="422" fromLane="1" toLane="1" via=":213_15_0" tl="213" linkIndex="15" dir="l" state="o"/>
    <connection from="216" to="-216" fromLane="1" toLane="1" via=":215_0_0" dir="t" state="M"/>
    <connection from="217" to="420" fromLane="0" toLane="0" via=":213_8_0" tl="213" linkIndex="8" dir="r" state="O"/>
    <connection from="217" to="422" fromLane="0" toLane="0" via=":213_9_0" tl="213" linkIndex="9" dir="s" state="O"/>
    <connection from="217" to="422" fromLane="1" toLane="1" via=":213_9_1" tl="213" linkIndex="10" dir="s" state="O"/>
    <connection from="217" to="-214" fromLane="1" toLane="1" via=":213_11_0" tl="213" linkIndex="11" dir="l" state="o"/>
    <connection from="22" to="-99" fromLane="0" toLane="0" via=":21_0_0" dir="l" state="M"/>
    <connection from="22" to="-99" fromLane="1" toLane="1" via=":21_0_1" dir="l" state="M"/>
    <connection from="223" to="429" fromLane="0" toLane="0" via=":222_0_0" tl="222" linkIndex="0" dir="r" state="o"/>
    <connection from="223" to="430" fromLane="1" toLane="1" via=":222_1_0" tl="222" linkIndex="1" dir="l" state="o"/>
    <connection from="239" to="431" fromLane="0" toLane="0" via=":238_4_0" tl="238" linkIndex="4" dir="r" state="O"/>
    <connection from="239" to="436" fromLane="0" toLane="0" via=":238_5_0" tl="238" linkIndex="5" dir="s" state="O"/>
    <connection from="239" to="436" fromLane="1" toLane="1" via=":238_5_1" tl="238" linkIndex="6" dir="s" state="O"/>
    <connection from="239" to="432" fromLane="1" toLane="1" via=":238_7_0" tl="238" linkIndex="7" dir="l" state="o"/>
    <connection from="241" to="437" fromLane="0" toLane="0" via=":240_2_0" dir="l" state="M"/>
    <connection from="241" to="437" fromLane="1" toLane="1" via=":240_2_1" dir="l" state="M"/>
    <connection from="247" to="-437" fromLane="0" toLane="0" via=":246_12_0" tl="246" linkIndex="12" dir="r" state="O"/>
    <connection from="247" to="439" fromLane="0" toLane="0" via=":246_13_0" tl="246" linkIndex="13" dir="s" state="O"/>
    <connection from="247" to="439" fromLane="1" toLane="1" via=":246_13_1" tl="246" linkIndex="14" dir="s" state="O"/>
    <connection from="247" to="440" fromLane="1" toLane="1" via=":246_15_0" tl="246" linkIndex="15" dir="l" state="o"/>
    <connection from="251" to="-251" fromLane="1" toLane="1" via=":250_0_0" dir="t" state="M"/>
    <connection from="253" to="-439" fromLane="0" toLane="0" via=":252_0_0" dir="r" state="M"/>
    <connection from="253" to="-439" fromLane="1" toLane="1" via=":252_0_1" dir="r" state="M"/>
    <connection from="255" to="-255" fromLane="1" toLane="1" via=":254_0_0" dir="t" state="M"/>
    <connection from="277" to="465" fromLane="0" toLane="0" via=":276_0_0" tl="276" linkIndex="0" dir="s" state="O"/>
    <connection from="277" to="465" fromLane="1" toLane="1" via=":276_0_1" tl="276" linkIndex="1" dir="s" state="O"/>
    <connection from="277" to="-440" fromLane="1" toLane="1" via=":276_2_0" tl="276" linkIndex="2" dir="l" state="o"/>
    <connection from="279" to="-279" fromLane="1" toLane="1" via=":278_0_0" dir="t" state="M"/>
    <connection from="281" to="-469" fromLane="0" toLane="0" via=":280_2_0" dir="r" state="M"/>
    <connection from="281" to="-469" fromLane="1" toLane="1" via=":280_2_1" dir="r" state="M"/>
    <connection from="283" to="-283" fromLane="1" toLane="1" via=":282_0_0" dir="t" state="M"/>
    <connection from="3" to="10" fromLane="0" toLane="0" via=":2_12_0" tl="2" linkIndex="12" dir="r" state="o"/>
    <connection from="3" to="16" fromLane="0" toLane="0" via=":2_13_0" tl="2" linkIndex="13" dir="s" state="o"/>
    <connection from="3" to="16" fromLane="1" toLane="1" via=":2_13_1" tl="2" linkIndex="14" dir="s" state="o"/>
    <connection from="3" to="12" fromLane="1" toLane="1" via=":2_15_0" tl="2" linkIndex="15" dir="l" state="o"/>
    <connection from="30" to="-73" fromLane="0" toLane="0" via=":29_0_0" tl="29" linkIndex="0" dir="s" state="O"/>
    <connection from="30" to="-73" fromLane="1" toLane="1" via=":29_0_1" tl="29" linkIndex="1" dir="s" state="O"/>
    <connection from="30" to="416" fromLane="1" toLane="1" via=":29_2_0" tl="29" linkIndex="2" dir="L" state="o"/>
    <connection from="30" to="396" fromLane="1" toLane="1" via=":29_3_0" tl="29" linkIndex="3" dir="l" state="o"/>
    <connection from="36" to="86" fromLane="0" toLane="0" via=":35_12_0" tl="35" linkIndex="12" dir="r" state="O"/>
    <connection from="36" to="98" fromLane="0" toLane="0" via=":35_13_0" tl="35" linkIndex="13" dir="s" state="o"/>
    <connection from="36" to="98" fromLane="1" toLane="1" via=":35_13_1" tl="35" linkIndex="14" dir="s" state="o"/>
    <connection from="36" to="92" fromLane="1" toLane="1" via=":35_15_0" tl="35" linkIndex="15" dir="l" state="o"/>
    <connection from="381" to="471" fromLane="0" toLane="0" via=":380_4_0" tl="380" linkIndex="4" dir="r" state="O"/>
    <connection from="381" to="481" fromLane="0" toLane="0" via=":380_5_0" tl="380" linkIndex="5" dir="s" state="O"/>
    <connection from="381" to="481" fromLane="1" toLane="1" via=":380_5_1" tl="380" linkIndex="6" dir="s" state="O"/>
    <connection from="381" to="469" fromLane="1" toLane="1" via=":380_7_0" tl="380" linkIndex="7" dir="l" state="o"/>
    <connection from="383" to="485" fromLane="0" toLane="0" via=":382_8_0" tl="382" linkIndex="8" dir="r" state="O"/>
    <connection from="383" to="495" fromLane="0" toLane="0" via=":382_9_0" tl="382" linkIndex="9" dir="s" state="O"/>
    <connection from="383" to="495" fromLane="1" toLane="1" via=":382_9_1" tl="382" linkIndex="10" dir="s" state="O"/>
    <connection from="383" to="487" fromLane="1" toLane="1" via=":382_11_0" tl="382" linkIndex="11" dir="l" state="o"/>
    <connection from="389" to="507" fromLane="0" toLane="0" via=":388_20_0" tl="388" linkIndex="20" dir="r" state="o"/>
    <connection from="389" to="497" fromLane="0" toLane="0" via=":388_21_0" tl="388" linkIndex="21" dir="R" state="o"/>
    <connection from="389" to="497" fromLane="1" toLane="1" via=":388_21_1" tl="388" linkIndex="22" dir="R" state="o"/>
    <connection from="389" to="509" fromLane="1" toLane="0" via=":388_23_0" tl="388" linkIndex="23" dir="s" state="o"/>
    <connection from="389" to="509" fromLane="1" toLane="1" via=":388_23_1" tl="388" linkIndex="24" dir="s" state="o"/>
    <connection from="389" to="501" fromLane="1" toLane="1" via=":388_25_0" tl="388" linkIndex="25" dir="l" state="o"/>
    <connection from="396" to="612" fromLane="0" toLane="0" via=":395_3_0" tl="395" linkIndex="3" dir="r" state="o"/>
    <connection from="396" to="-431" fromLane="1" toLane="1" via=":395_4_0" tl="395" linkIndex="4" dir="l" state="o"/>
    <connection from="416" to="614" fromLane="0" toLane="0" via=":415_0_0" tl="415" linkIndex="0" dir="s" state="O"/>
    <connection from="416" to="614" fromLane="1" toLane="1" via=":415_0_1" tl="415" linkIndex="1" dir="s" state="O"/>
    <connection from="416" to="646" fromLane="1" toLane="1" via=":415_2_0" tl="415" linkIndex="2" dir="L" state="o"/>
    <connection from="416" to="-612" fromLane="1" toLane="1" via=":415_3_0" tl="415" linkIndex="3" dir="l" state="o"/>
    <connection from="420" to="-430" fromLane="0" toLane="0" via=":419_0_0" dir="r" state="M"/>
    <connection from="420" to="-430" fromLane="1" toLane="1" via=":419_0_1" dir="r" state="M"/>
    <connection from="422" to="-422" fromLane="1" toLane="1" via=":421_0_0" dir="t" state="M"/>
    <connection from="429" to="-432" fromLane="0" toLane="0" via=":428_0_0" dir="s" state="M"/>
    <connection from="429" to="-432" fromLane="1" toLane="1" via=":428_0_1" dir="s" state="M"/>
    <connection from="430" to="-420" fromLane="0" toLane="0" via=":419_2_0" dir="l" state="M"/>
    <connection from="430" to="-420" fromLane="1" toLane="1" via=":419_2_1" dir="l" state="M"/>
    <connection from="431" to="-396" fromLane="0" toLane="0" via=":395_5_0" tl="395" linkIndex="5" dir="r" state="O"/>
    <connection from="431" to="612" fromLane="0" toLane="0" via=":395_6_0" tl="395" linkIndex="6" dir="s" state="O"/>
    <connection from="431" to="612" fromLane="1" toLane="1" via=":395_6_1" tl="395" linkIndex="7" dir="s" state="O"/>
    <connection from="432" to="-429" fromLane="0" toLane="0" via=":428_2_0" dir="s" state="M"/>
    <connection from="432" to="-429" fromLane="1" toLane="1" via=":428_2_1" dir="s" state="M"/>
    <connection from="436" to="-436" fromLane="1" toLane="1" via=":435_0_0" dir="t" state="M"/>
    <connection from="437" to="439" fromLane="0" toLane="0" via=":246_8_0" tl="246" linkIndex="8" dir="s" state="o"/>
    <connection from="437" to="439" fromLane="1" toLane="1" via=":246_8_1" tl="246" linkIndex="9" dir="s" state="o"/>
    <connection from="437" to="440" fromLane="1" toLane="1" via=":246_10_0" tl="246" linkIndex="10" dir="L" state="o"/>
    <connection from="437" to="-247" fromLane="1" toLane="1" via=":246_11_0" tl="246" linkIndex="11" dir="l" state="o"/>
    <connection from="439" to="-253" fromLane="0" toLane="0" via=":252_2_0" dir="l" state="M"/>
    <connection from="439" to="-253" fromLane="1" toLane="1" via=":252_2_1" dir="l" state="M"/>
    <connection from="440" to="-277" fromLane="0" toLane="0" via=":276_3_0" tl="276" linkIndex="3" dir="r" state="o"/>
    <connection from="440" to="-277" fromLane="1" toLane="1" via=":276_3_1" tl="276" linkIndex="4" dir="r" state="o"/>
    <connection from="440" to="465" fromLane="1" toLane="1" via=":276_5_0" tl="276" linkIndex="5" dir="l" state="o"/>
    <connection from="465" to="-465" fromLane="1" toLane="1" via=":464_0_0" dir="t" state="M"/>
    <connection from="469" to="-281" fromLane="0" toLane="0" via=":280_0_0" dir="l" state="M"/>
    <connection from="469" to="-281" fromLane="1" toLane="1" via=":280_0_1" dir="l" state="M"/>
    <connection from="471" to="-471" fromLane="1" toLane="1" via=":470_0_0" dir="t" state="M"/>
    <connection from="481" to="-481" fromLane="1" toLane="1" via=":480_0_0" dir="t" state="M"/>
    <connection from="485" to="-485" fromLane="1" toLane="1" via=":484_0_0" dir="t" state="M"/>
    <connection from="487" to="-487" fromLane="1" toLane="1" via=":486_0_0" dir="t" state="M"/>
    <connection from="495" to="-495" fromLane="1" toLane="1" via=":494_0_0" dir="t" state="M"/>
    <connection from="497" to="-497" fromLane="1" toLane="1" via=":496_0_0" dir="t" state="M"/>
    <connection from="5" to="20" fromLane="0" toLane="0" via=":4_0_0" tl="4" linkIndex="0" dir="s" state="O"/>
    <connection from="5" to="20" fromLane="1" toLane="1" via=":4_0_1" tl="4" linkIndex="1" dir="s" state="O"/>
    <connection from="5" to="18" fromLane="1" toLane="1" via=":4_2_0" tl="4" linkIndex="2" dir="l" state="o"/>
    <connection from="501" to="-501" fromLane="1" toLane="1" via=":500_0_0" dir="t" state="M"/>
    <connection from="507" to="-507" fromLane="1" toLane="1" via=":506_0_0" dir="t" state="M"/>
    <connection from="509" to="-509" fromLane="1" toLane="1" via=":508_0_0" dir="t" state="M"/>
    <connection from="612" to="-416" fromLane="0" toLane="0" via=":415_4_0" tl="415" linkIndex="4" dir="r" state="o"/>
    <connection from="612" to="614" fromLane="0" toLane="0" via=":415_5_0" tl="415" linkIndex="5" dir="L" state="o"/>
    <connection from="612" to="614" fromLane="1" toLane="1" via=":415_5_1" tl="415" linkIndex="6" dir="L" state="o"/>
    <connection from="612" to="646" fromLane="1" toLane="1" via=":415_7_0" tl="415" linkIndex="7" dir="l" state="o"/>
    <connection from="614" to="-614" fromLane="1" toLane="1" via=":613_0_0" dir="t" state="M"/>
    <connection from="62" to="99" fromLane="0" toLane="0" via=":61_0_0" tl="61" linkIndex="0" dir="r" state="o"/>
    <connection from="62" to="239" fromLane="0" toLane="0" via=":61_1_0" tl="61" linkIndex="1" dir="s" state="o"/>
    <connection from="62" to="239" fromLane="1" toLane="1" via=":61_1_1" tl="61" linkIndex="2" dir="s" state="o"/>
    <connection from="62" to="-86" fromLane="1" toLane="1" via=":61_3_0" tl="61" linkIndex="3" dir="l" state="o"/>
    <connection from="646" to="-646" fromLane="1" toLane="1" via=":645_0_0" dir="t" state="M"/>
    <connection from="66" to="101" fromLane="0" toLane="0" via=":65_6_0" tl="65" linkIndex="6" dir="r" state="o"/>
    <connection from="66" to="107" fromLane="1" toLane="1" via=":65_7_0" tl="65" linkIndex="7" dir="l" state="o"/>
    <connection from="69" to="132" fromLane="0" toLane="0" via=":68_3_0" tl="68" linkIndex="3" dir="r" state="o"/>
    <connection from="69" to="132" fromLane="1" toLane="1" via=":68_3_1" tl="68" linkIndex="4" dir="r" state="o"/>
    <connection from="69" to="130" fromLane="1" toLane="1" via=":68_5_0" tl="68" linkIndex="5" dir="l" state="o"/>
    <connection from="7" to="30" fromLane="0" toLane="0" via=":6_0_0" tl="6" linkIndex="0" dir="r" state="o"/>
    <connection from="7" to="22" fromLane="0" toLane="0" via=":6_1_0" tl="6" linkIndex="1" dir="R" state="o"/>
    <connection from="7" to="22" fromLane="1" toLane="1" via=":6_1_1" tl="6" linkIndex="2" dir="R" state="o"/>
    <connection from="7" to="62" fromLane="1" toLane="0" via=":6_3_0" tl="6" linkIndex="3" dir="s" state="o"/>
    <connection from="7" to="62" fromLane="1" toLane="1" via=":6_3_1" tl="6" linkIndex="4" dir="s" state="o"/>
    <connection from="7" to="36" fromLane="1" toLane="1" via=":6_5_0" tl="6" linkIndex="5" dir="l" state="o"/>
    <connection from="71" to="-130" fromLane="0" toLane="0" via=":70_3_0" tl="70" linkIndex="3" dir="r" state="o"/>
    <connection from="71" to="133" fromLane="1" toLane="1" via=":70_4_0" tl="70" linkIndex="4" dir="l" state="o"/>
    <connection from="72" to="-20" fromLane="0" toLane="0" via=":19_3_0" tl="19" linkIndex="3" dir="r" state="o"/>
    <connection from="72" to="83" fromLane="1" toLane="1" via=":19_4_0" tl="19" linkIndex="4" dir="l" state="o"/>
    <connection from="73" to="416" fromLane="0" toLane="0" via=":29_12_0" tl="29" linkIndex="12" dir="r" state="O"/>
    <connection from="73" to="396" fromLane="0" toLane="1" via=":29_13_0" tl="29" linkIndex="13" dir="R" state="O"/>
    <connection from="73" to="-30" fromLane="0" toLane="0" via=":29_14_0" tl="29" linkIndex="14" dir="s" state="O"/>
    <connection from="73" to="-30" fromLane="1" toLane="1" via=":29_14_1" tl="29" linkIndex="15" dir="s" state="O"/>
    <connection from="77" to="134" fromLane="0" toLane="0" via=":76_3_0" tl="76" linkIndex="3" dir="r" state="O"/>
    <connection from="77" to="136" fromLane="0" toLane="0" via=":76_4_0" tl="76" linkIndex="4" dir="s" state="O"/>
    <connection from="77" to="136" fromLane="1" toLane="1" via=":76_4_1" tl="76" linkIndex="5" dir="s" state="O"/>
    <connection from="83" to="140" fromLane="0" toLane="0" via=":82_3_0" tl="82" linkIndex="3" dir="r" state="o"/>
    <connection from="83" to="140" fromLane="1" toLane="1" via=":82_3_1" tl="82" linkIndex="4" dir="r" state="o"/>
    <connection from="83" to="-134" fromLane="1" toLane="1" via=":82_5_0" tl="82" linkIndex="5" dir="l" state="o"/>
    <connection from="86" to="-62" fromLane="0" toLane="0" via=":61_4_0" tl="61" linkIndex="4" dir="r" state="O"/>
    <connection from="86" to="99" fromLane="0" toLane="0" via=":61_5_0" tl="61" linkIndex="5" dir="s" state="O"/>
    <connection from="86" to="99" fromLane="1" toLane="1" via=":61_5_1" tl="61" linkIndex="6" dir="s" state="O"/>
    <connection from="86" to="239" fromLane="1" toLane="1" via=":61_7_0" tl="61" linkIndex="7" dir="L" state="o"/>
    <connection from="9" to="66" fromLane="0" toLane="0" via=":8_6_0" tl="8" linkIndex="6" dir="s" state="O"/>
    <connection from="9" to="66" fromLane="1" toLane="1" via=":8_6_1" tl="8" linkIndex="7" dir="s" state="O"/>
    <connection from="9" to="-10" fromLane="1" toLane="1" via=":8_8_0" tl="8" linkIndex="8" dir="l" state="o"/>
    <connection from="92" to="214" fromLane="0" toLane="0" via=":91_5_0" tl="91" linkIndex="5" dir="r" state="O"/>
    <connection from="92" to="-101" fromLane="0" toLane="0" via=":91_6_0" tl="91" linkIndex="6" dir="R" state="O"/>
    <connection from="92" to="-101" fromLane="1" toLane="1" via=":91_6_1" tl="91" linkIndex="7" dir="R" state="O"/>
    <connection from="98" to="216" fromLane="0" toLane="0" via=":97_0_0" tl="97" linkIndex="0" dir="r" state="O"/>
    <connection from="98" to="223" fromLane="0" toLane="0" via=":97_1_0" tl="97" linkIndex="1" dir="s" state="O"/>
    <connection from="98" to="223" fromLane="1" toLane="1" via=":97_1_1" tl="97" linkIndex="2" dir="s" state="O"/>
    <connection from="98" to="217" fromLane="1" toLane="1" via=":97_3_0" tl="97" linkIndex="3" dir="l" state="o"/>
    <connection from="99" to="-22" fromLane="0" toLane="0" via=":21_2_0" dir="r" state="M"/>
    <connection from="99" to="-22" fromLane="1" toLane="1" via=":21_2_1" dir="r" state="M"/>

    <connection from=":1_0" to="5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_1" to="7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_1" to="7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_3" to="9" fromLane="0" toLane="1" via=":1_16_0" dir="l" state="m"/>
    <connection from=":1_16" to="9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_4" to="3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_5" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_5" to="5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_7" to="7" fromLane="0" toLane="1" via=":1_17_0" dir="l" state="m"/>
    <connection from=":1_17" to="7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_8" to="9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_9" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_9" to="3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_11" to="5" fromLane="0" toLane="1" via=":1_18_0" dir="l" state="m"/>
    <connection from=":1_18" to="5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_12" to="7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_13" to="9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_13" to="9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_15" to="3" fromLane="0" toLane="1" via=":1_19_0" dir="l" state="m"/>
    <connection from=":1_19" to="3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":106_0" to="-107" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_0" to="-107" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":106_2" to="241" fromLane="0" toLane="1" via=":106_8_0" dir="l" state="m"/>
    <connection from=":106_8" to="241" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":106_3" to="247" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":106_4" to="-107" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":106_5" to="241" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":106_6" to="247" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_6" to="247" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":108_0" to="-109" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":108_0" to="-109" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":108_2" to="-133" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":108_2" to="-133" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":11_0" to="129" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_1" to="-12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_1" to="-12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":11_3" to="109" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_3" to="109" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":11_5" to="129" fromLane="0" toLane="1" via=":11_9_0" dir="l" state="m"/>
    <connection from=":11_9" to="129" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":11_6" to="-12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":11_6" to="-12" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":11_8" to="109" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":128_0" to="-129" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":131_0" to="-132" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_1" to="277" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":131_2" to="253" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_2" to="253" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":131_4" to="251" fromLane="0" toLane="1" via=":131_25_0" dir="l" state="m"/>
    <connection from=":131_25" to="251" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":131_5" to="255" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_6" to="-132" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":131_7" to="277" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_7" to="277" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":131_9" to="253" fromLane="0" toLane="1" via=":131_26_0" dir="l" state="m"/>
    <connection from=":131_26" to="253" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":131_10" to="251" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_11" to="255" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_11" to="255" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":131_13" to="-132" fromLane="0" toLane="1" via=":131_27_0" dir="L" state="m"/>
    <connection from=":131_27" to="-132" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":131_14" to="277" fromLane="0" toLane="1" via=":131_28_0" dir="l" state="m"/>
    <connection from=":131_28" to="277" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":131_15" to="253" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_16" to="251" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_16" to="251" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":131_18" to="255" fromLane="0" toLane="1" via=":131_29_0" dir="L" state="m"/>
    <connection from=":131_29" to="255" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":131_19" to="-132" fromLane="0" toLane="1" via=":131_30_0" dir="l" state="m"/>
    <connection from=":131_30" to="-132" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":131_20" to="277" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_21" to="253" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":131_22" to="251" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_22" to="251" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":131_24" to="255" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":135_0" to="381" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":135_1" to="281" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":135_2" to="283" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":135_2" to="283" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":135_4" to="-136" fromLane="0" toLane="1" via=":135_25_0" dir="l" state="m"/>
    <connection from=":135_25" to="-136" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":135_5" to="279" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":135_6" to="381" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":135_7" to="281" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":135_7" to="281" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":135_9" to="283" fromLane="0" toLane="1" via=":135_26_0" dir="l" state="m"/>
    <connection from=":135_26" to="283" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":135_10" to="-136" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":135_11" to="279" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":135_11" to="279" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":135_13" to="381" fromLane="0" toLane="1" via=":135_27_0" dir="L" state="m"/>
    <connection from=":135_27" to="381" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":135_14" to="281" fromLane="0" toLane="1" via=":135_28_0" dir="l" state="m"/>
    <connection from=":135_28" to="281" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":135_15" to="283" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":135_16" to="-136" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":135_16" to="-136" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":135_18" to="279" fromLane="0" toLane="1" via=":135_29_0" dir="L" state="m"/>
    <connection from=":135_29" to="279" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":135_19" to="381" fromLane="0" toLane="1" via=":135_30_0" dir="l" state="m"/>
    <connection from=":135_30" to="381" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":135_20" to="281" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":135_21" to="283" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":135_22" to="-136" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":135_22" to="-136" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":135_24" to="279" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":139_0" to="-140" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":139_0" to="-140" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":139_2" to="389" fromLane="0" toLane="1" via=":139_9_0" dir="l" state="m"/>
    <connection from=":139_9" to="389" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":139_3" to="383" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":139_3" to="383" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":139_5" to="-140" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":139_6" to="389" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":139_7" to="383" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":139_7" to="383" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":15_0" to="-16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_0" to="-16" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":15_2" to="69" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":15_3" to="71" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":15_4" to="-16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_4" to="-16" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":15_6" to="69" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_6" to="69" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":15_8" to="71" fromLane="0" toLane="1" via=":15_9_0" dir="l" state="m"/>
    <connection from=":15_9" to="71" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":17_0" to="77" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_1" to="73" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":17_1" to="73" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":17_3" to="-18" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":17_4" to="72" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_5" to="77" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_5" to="77" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":17_7" to="73" fromLane="0" toLane="1" via=":17_16_0" dir="l" state="m"/>
    <connection from=":17_16" to="73" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":17_8" to="-18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":17_9" to="72" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":17_10" to="77" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_10" to="77" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":17_12" to="73" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":17_13" to="-18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_13" to="-18" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":17_15" to="72" fromLane="0" toLane="1" via=":17_17_0" dir="l" state="m"/>
    <connection from=":17_17" to="72" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":19_0" to="83" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_0" to="83" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":19_2" to="-72" fromLane="0" toLane="1" via=":19_8_0" dir="l" state="m"/>
    <connection from=":19_8" to="-72" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":19_3" to="-20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_4" to="83" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":19_5" to="-72" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_6" to="-20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_6" to="-20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_0" to="-3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_1" to="10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_1" to="10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_3" to="16" fromLane="0" toLane="1" via=":2_16_0" dir="l" state="m"/>
    <connection from=":2_16" to="16" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_4" to="12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_5" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_5" to="-3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_7" to="10" fromLane="0" toLane="1" via=":2_17_0" dir="l" state="m"/>
    <connection from=":2_17" to="10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_8" to="16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_9" to="12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_9" to="12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_11" to="-3" fromLane="0" toLane="1" via=":2_18_0" dir="l" state="m"/>
    <connection from=":2_18" to="-3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_12" to="10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_13" to="16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_13" to="16" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_15" to="12" fromLane="0" toLane="1" via=":2_19_0" dir="l" state="m"/>
    <connection from=":2_19" to="12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":21_0" to="-99" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21_0" to="-99" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":21_2" to="-22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":21_2" to="-22" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":213_0" to="-214" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":213_1" to="-217" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":213_1" to="-217" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":213_3" to="420" fromLane="0" toLane="1" via=":213_16_0" dir="L" state="m"/>
    <connection from=":213_16" to="420" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":213_4" to="422" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":213_5" to="-214" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":213_5" to="-214" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":213_7" to="-217" fromLane="0" toLane="1" via=":213_17_0" dir="l" state="m"/>
    <connection from=":213_17" to="-217" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":213_8" to="420" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":213_9" to="422" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":213_9" to="422" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":213_11" to="-214" fromLane="0" toLane="1" via=":213_18_0" dir="l" state="m"/>
    <connection from=":213_18" to="-214" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":213_12" to="-217" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":213_13" to="420" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":213_13" to="420" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":213_15" to="422" fromLane="0" toLane="1" via=":213_19_0" dir="l" state="m"/>
    <connection from=":213_19" to="422" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":215_0" to="-216" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":222_0" to="429" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":222_1" to="430" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":222_2" to="-223" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":222_3" to="429" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_3" to="429" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":222_5" to="430" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":222_5" to="430" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":222_7" to="-223" fromLane="0" toLane="1" via=":222_8_0" dir="l" state="m"/>
    <connection from=":222_8" to="-223" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":238_0" to="436" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":238_1" to="432" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":238_1" to="432" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":238_3" to="-239" fromLane="0" toLane="1" via=":238_16_0" dir="l" state="m"/>
    <connection from=":238_16" to="-239" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":238_4" to="431" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":238_5" to="436" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":238_5" to="436" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":238_7" to="432" fromLane="0" toLane="1" via=":238_17_0" dir="l" state="m"/>
    <connection from=":238_17" to="432" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":238_8" to="-239" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":238_9" to="431" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":238_9" to="431" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":238_11" to="436" fromLane="0" toLane="1" via=":238_18_0" dir="l" state="m"/>
    <connection from=":238_18" to="436" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":238_12" to="432" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":238_13" to="-239" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":238_13" to="-239" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":238_15" to="431" fromLane="0" toLane="1" via=":238_19_0" dir="l" state="m"/>
    <connection from=":238_19" to="431" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":240_0" to="-241" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":240_0" to="-241" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":240_2" to="437" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":240_2" to="437" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":246_0" to="-247" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":246_1" to="-437" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_1" to="-437" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":246_3" to="439" fromLane="0" toLane="1" via=":246_16_0" dir="l" state="m"/>
    <connection from=":246_16" to="439" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":246_4" to="440" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":246_5" to="-247" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":246_5" to="-247" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":246_7" to="-437" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":246_8" to="439" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_8" to="439" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":246_10" to="440" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":246_11" to="-247" fromLane="0" toLane="1" via=":246_17_0" dir="l" state="m"/>
    <connection from=":246_17" to="-247" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":246_12" to="-437" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":246_13" to="439" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_13" to="439" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":246_15" to="440" fromLane="0" toLane="1" via=":246_18_0" dir="l" state="m"/>
    <connection from=":246_18" to="440" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":250_0" to="-251" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":252_0" to="-439" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252_0" to="-439" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":252_2" to="-253" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252_2" to="-253" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":254_0" to="-255" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":276_0" to="465" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276_0" to="465" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":276_2" to="-440" fromLane="0" toLane="1" via=":276_9_0" dir="l" state="m"/>
    <connection from=":276_9" to="-440" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":276_3" to="-277" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":276_3" to="-277" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":276_5" to="465" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":276_6" to="-440" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":276_7" to="-277" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276_7" to="-277" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":278_0" to="-279" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":280_0" to="-281" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":280_0" to="-281" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":280_2" to="-469" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":280_2" to="-469" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":282_0" to="-283" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":29_0" to="-73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_0" to="-73" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":29_2" to="416" fromLane="0" toLane="1" via=":29_16_0" dir="L" state="m"/>
    <connection from=":29_16" to="416" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":29_3" to="396" fromLane="0" toLane="1" via=":29_17_0" dir="l" state="m"/>
    <connection from=":29_17" to="396" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":29_4" to="-30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":29_5" to="-73" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":29_5" to="-73" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":29_7" to="416" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":29_8" to="396" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":29_9" to="-30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_9" to="-30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":29_11" to="-73" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":29_12" to="416" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":29_13" to="396" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":29_14" to="-30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_14" to="-30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":35_0" to="-36" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":35_1" to="86" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":35_2" to="98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35_2" to="98" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":35_4" to="92" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35_4" to="92" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":35_6" to="-36" fromLane="0" toLane="1" via=":35_16_0" dir="L" state="m"/>
    <connection from=":35_16" to="-36" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":35_7" to="86" fromLane="0" toLane="1" via=":35_17_0" dir="l" state="m"/>
    <connection from=":35_17" to="86" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":35_8" to="98" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":35_9" to="92" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":35_9" to="92" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":35_11" to="-36" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":35_12" to="86" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":35_13" to="98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35_13" to="98" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":35_15" to="92" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":380_0" to="481" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":380_1" to="469" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":380_1" to="469" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":380_3" to="-381" fromLane="0" toLane="1" via=":380_16_0" dir="l" state="m"/>
    <connection from=":380_16" to="-381" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":380_4" to="471" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":380_5" to="481" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":380_5" to="481" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":380_7" to="469" fromLane="0" toLane="1" via=":380_17_0" dir="l" state="m"/>
    <connection from=":380_17" to="469" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":380_8" to="-381" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":380_9" to="471" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":380_9" to="471" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":380_11" to="481" fromLane="0" toLane="1" via=":380_18_0" dir="l" state="m"/>
    <connection from=":380_18" to="481" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":380_12" to="469" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":380_13" to="-381" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":380_13" to="-381" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":380_15" to="471" fromLane="0" toLane="1" via=":380_19_0" dir="l" state="m"/>
    <connection from=":380_19" to="471" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":382_0" to="487" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":382_1" to="-383" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":382_1" to="-383" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":382_3" to="485" fromLane="0" toLane="1" via=":382_16_0" dir="l" state="m"/>
    <connection from=":382_16" to="485" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":382_4" to="495" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":382_5" to="487" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":382_5" to="487" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":382_7" to="-383" fromLane="0" toLane="1" via=":382_17_0" dir="l" state="m"/>
    <connection from=":382_17" to="-383" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":382_8" to="485" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":382_9" to="495" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":382_9" to="495" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":382_11" to="487" fromLane="0" toLane="1" via=":382_18_0" dir="l" state="m"/>
    <connection from=":382_18" to="487" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":382_12" to="-383" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":382_13" to="485" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":382_13" to="485" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":382_15" to="495" fromLane="0" toLane="1" via=":382_19_0" dir="l" state="m"/>
    <connection from=":382_19" to="495" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":388_0" to="-389" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":388_1" to="507" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":388_1" to="507" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":388_3" to="497" fromLane="0" toLane="1" via=":388_26_0" dir="L" state="m"/>
    <connection from=":388_26" to="497" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":388_4" to="509" fromLane="0" toLane="1" via=":388_27_0" dir="l" state="m"/>
    <connection from=":388_27" to="509" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":388_5" to="501" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":388_6" to="-389" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":388_6" to="-389" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":388_8" to="507" fromLane="0" toLane="1" via=":388_28_0" dir="L" state="m"/>
    <connection from=":388_28" to="507" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":388_9" to="497" fromLane="0" toLane="1" via=":388_29_0" dir="l" state="m"/>
    <connection from=":388_29" to="497" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":388_10" to="509" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":388_11" to="501" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":388_12" to="-389" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":388_12" to="-389" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":388_14" to="507" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":388_15" to="497" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":388_16" to="509" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":388_17" to="501" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":388_17" to="501" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":388_19" to="-389" fromLane="0" toLane="1" via=":388_30_0" dir="l" state="m"/>
    <connection from=":388_30" to="-389" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":388_20" to="507" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":388_21" to="497" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":388_21" to="497" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":388_23" to="509" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":388_23" to="509" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":388_25" to="501" fromLane="0" toLane="1" via=":388_31_0" dir="l" state="m"/>
    <connection from=":388_31" to="501" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":395_0" to="-431" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":395_0" to="-431" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":395_2" to="-396" fromLane="0" toLane="1" via=":395_8_0" dir="l" state="m"/>
    <connection from=":395_8" to="-396" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":395_3" to="612" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":395_4" to="-431" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":395_5" to="-396" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":395_6" to="612" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":395_6" to="612" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4_0" to="20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_0" to="20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4_2" to="18" fromLane="0" toLane="1" via=":4_9_0" dir="l" state="m"/>
    <connection from=":4_9" to="18" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":4_3" to="-5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_3" to="-5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":4_5" to="20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":4_6" to="18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_7" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_7" to="-5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":415_0" to="614" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":415_0" to="614" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":415_2" to="646" fromLane="0" toLane="1" via=":415_16_0" dir="L" state="m"/>
    <connection from=":415_16" to="646" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":415_3" to="-612" fromLane="0" toLane="1" via=":415_17_0" dir="l" state="m"/>
    <connection from=":415_17" to="-612" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":415_4" to="-416" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":415_5" to="614" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":415_5" to="614" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":415_7" to="646" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":415_8" to="-612" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":415_9" to="-416" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":415_9" to="-416" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":415_11" to="614" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":415_12" to="646" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":415_13" to="-612" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":415_14" to="-416" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":415_14" to="-416" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":419_0" to="-430" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":419_0" to="-430" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":419_2" to="-420" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":419_2" to="-420" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":421_0" to="-422" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":428_0" to="-432" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":428_0" to="-432" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":428_2" to="-429" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":428_2" to="-429" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":435_0" to="-436" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":464_0" to="-465" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":470_0" to="-471" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":480_0" to="-481" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":484_0" to="-485" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":486_0" to="-487" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":494_0" to="-495" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":496_0" to="-497" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":500_0" to="-501" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":506_0" to="-507" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":508_0" to="-509" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":6_0" to="30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_1" to="22" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":6_1" to="22" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":6_3" to="62" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_3" to="62" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_5" to="36" fromLane="0" toLane="1" via=":6_26_0" dir="l" state="m"/>
    <connection from=":6_26" to="36" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_6" to="-7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_7" to="30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_7" to="30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_9" to="22" fromLane="0" toLane="1" via=":6_27_0" dir="L" state="m"/>
    <connection from=":6_27" to="22" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":6_10" to="62" fromLane="0" toLane="1" via=":6_28_0" dir="l" state="m"/>
    <connection from=":6_28" to="62" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_11" to="36" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_12" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_12" to="-7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_14" to="30" fromLane="0" toLane="1" via=":6_29_0" dir="L" state="m"/>
    <connection from=":6_29" to="30" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":6_15" to="22" fromLane="0" toLane="1" via=":6_30_0" dir="l" state="m"/>
    <connection from=":6_30" to="22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_16" to="62" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_17" to="36" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":6_18" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_18" to="-7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_20" to="30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_21" to="22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_22" to="62" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":6_23" to="36" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_23" to="36" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_25" to="-7" fromLane="0" toLane="1" via=":6_31_0" dir="l" state="m"/>
    <connection from=":6_31" to="-7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":61_0" to="99" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":61_1" to="239" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_1" to="239" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":61_3" to="-86" fromLane="0" toLane="1" via=":61_16_0" dir="l" state="m"/>
    <connection from=":61_16" to="-86" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":61_4" to="-62" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":61_5" to="99" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_5" to="99" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":61_7" to="239" fromLane="0" toLane="1" via=":61_17_0" dir="L" state="m"/>
    <connection from=":61_17" to="239" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":61_8" to="-86" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":61_9" to="-62" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_9" to="-62" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":61_11" to="99" fromLane="0" toLane="1" via=":61_18_0" dir="l" state="m"/>
    <connection from=":61_18" to="99" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":61_12" to="239" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":61_13" to="-86" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_13" to="-86" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":61_15" to="-62" fromLane="0" toLane="1" via=":61_19_0" dir="l" state="m"/>
    <connection from=":61_19" to="-62" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":613_0" to="-614" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":645_0" to="-646" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":65_0" to="-66" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":65_1" to="101" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":65_1" to="101" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":65_3" to="107" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":65_3" to="107" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":65_5" to="-66" fromLane="0" toLane="1" via=":65_8_0" dir="l" state="m"/>
    <connection from=":65_8" to="-66" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":65_6" to="101" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":65_7" to="107" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":68_0" to="130" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":68_0" to="130" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":68_2" to="-69" fromLane="0" toLane="1" via=":68_9_0" dir="l" state="m"/>
    <connection from=":68_9" to="-69" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":68_3" to="132" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":68_3" to="132" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":68_5" to="130" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":68_6" to="-69" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":68_7" to="132" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":68_7" to="132" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":70_0" to="133" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":70_0" to="133" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":70_2" to="-71" fromLane="0" toLane="1" via=":70_8_0" dir="l" state="m"/>
    <connection from=":70_8" to="-71" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":70_3" to="-130" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":70_4" to="133" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":70_5" to="-71" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":70_6" to="-130" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":70_6" to="-130" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":76_0" to="136" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":76_0" to="136" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":76_2" to="-77" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":76_3" to="134" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":76_4" to="136" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":76_4" to="136" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":76_6" to="-77" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":76_6" to="-77" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":76_8" to="134" fromLane="0" toLane="1" via=":76_9_0" dir="l" state="m"/>
    <connection from=":76_9" to="134" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":8_0" to="-9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":8_1" to="66" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_1" to="66" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8_3" to="-10" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":8_4" to="-9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_4" to="-9" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8_6" to="66" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_6" to="66" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8_8" to="-10" fromLane="0" toLane="1" via=":8_9_0" dir="l" state="m"/>
    <connection from=":8_9" to="-10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":82_0" to="-134" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_0" to="-134" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":82_2" to="-83" fromLane="0" toLane="1" via=":82_9_0" dir="l" state="m"/>
    <connection from=":82_9" to="-83" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":82_3" to="140" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":82_3" to="140" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":82_5" to="-134" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":82_6" to="-83" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":82_7" to="140" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_7" to="140" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":91_0" to="-92" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":91_0" to="-92" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":91_2" to="214" fromLane="0" toLane="1" via=":91_8_0" dir="l" state="m"/>
    <connection from=":91_8" to="214" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":91_3" to="-101" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_4" to="-92" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":91_5" to="214" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_6" to="-101" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":91_6" to="-101" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":97_0" to="216" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":97_1" to="223" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":97_1" to="223" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":97_3" to="217" fromLane="0" toLane="1" via=":97_16_0" dir="l" state="m"/>
    <connection from=":97_16" to="217" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":97_4" to="-98" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":97_5" to="216" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":97_5" to="216" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":97_7" to="223" fromLane="0" toLane="1" via=":97_17_0" dir="l" state="m"/>
    <connection from=":97_17" to="223" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":97_8" to="217" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":97_9" to="-98" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":97_9" to="-98" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":97_11" to="216" fromLane="0" toLane="1" via=":97_18_0" dir="l" state="m"/>
    <connection from=":97_18" to="216" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":97_12" to="223" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":97_13" to="217" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":97_13" to="217" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":97_15" to="-98" fromLane="0" toLane="1" via=":97_19_0" dir="l" state="m"/>
    <connection from=":97_19" to="-98" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
