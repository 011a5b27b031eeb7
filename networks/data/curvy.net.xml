<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T15:34:05.214202+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/tmp/tmprbg_m25h/plain.nod.xml"/>
        <edge-files value="/tmp/tmprbg_m25h/plain.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/networks/data/curvy.net.xml"/>
    </output>

    <building_defaults>
        <default.junctions.radius value="10"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="true"/>
    </tls_building>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="1114.07,830.37" convBoundary="0.00,0.00,1636.83,1315.71" origBoundary="-1114.07,-830.37,522.76,485.33" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="13.89" length="24.47" shape="1124.24,825.05 1120.42,828.60 1115.84,833.92 1111.66,839.56 1109.06,844.07"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" speed="13.89" length="2.05" shape="1124.24,825.05 1122.35,825.82"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" speed="3.65" length="1.31" shape="1124.24,825.05 1122.93,825.09"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" speed="13.89" length="23.25" shape="1122.35,825.82 1119.37,827.03 1112.24,828.53 1104.93,829.41 1099.54,829.52"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" speed="3.65" length="3.36" shape="1122.93,825.09 1122.80,825.10 1122.01,824.68 1121.87,823.80 1122.38,822.45"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="13.89" length="22.80" shape="1100.14,826.36 1105.14,826.33 1111.60,825.65 1117.89,824.35 1122.38,822.45"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="9.39" length="24.64" shape="1100.14,826.36 1106.59,827.96 1110.22,831.44 1111.05,836.81 1109.06,844.07"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="3.66" length="4.70" shape="1100.14,826.36 1101.17,827.38 1101.42,828.24 1100.88,828.96 1099.54,829.52"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" speed="8.13" length="18.16" shape="1106.24,842.50 1107.69,837.19 1107.05,833.25 1104.34,830.70 1099.54,829.52"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="13.89" length="25.86" shape="1106.24,842.50 1109.00,837.83 1113.50,831.83 1118.41,826.16 1122.38,822.45"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" speed="3.66" length="1.45" shape="1106.24,842.50 1107.54,841.84"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" speed="3.66" length="3.25" shape="1107.54,841.84 1108.44,841.88 1108.94,842.62 1109.06,844.07"/>
    </edge>
    <edge id=":1005_0" function="internal">
        <lane id=":1005_0_0" index="0" speed="7.56" length="16.38" shape="656.63,745.49 652.27,743.07 648.78,742.87 646.17,744.89 644.43,749.14"/>
    </edge>
    <edge id=":1005_1" function="internal">
        <lane id=":1005_1_0" index="0" speed="13.89" length="28.68" shape="656.63,745.49 651.38,740.72 647.39,735.07 644.64,728.53 643.14,721.11"/>
    </edge>
    <edge id=":1005_2" function="internal">
        <lane id=":1005_2_0" index="0" speed="3.69" length="4.81" shape="656.63,745.49 656.47,744.02 656.85,743.17 657.74,742.96 659.17,743.39"/>
    </edge>
    <edge id=":1005_3" function="internal">
        <lane id=":1005_3_0" index="0" speed="13.89" length="26.78" shape="646.32,720.76 647.72,727.55 650.33,733.58 654.14,738.86 659.17,743.39"/>
    </edge>
    <edge id=":1005_4" function="internal">
        <lane id=":1005_4_0" index="0" speed="13.89" length="28.49" shape="646.32,720.76 646.42,726.61 646.02,734.99 645.30,743.36 644.43,749.14"/>
    </edge>
    <edge id=":1005_5" function="internal">
        <lane id=":1005_5_0" index="0" speed="3.65" length="1.44" shape="646.32,720.76 645.66,722.04"/>
    </edge>
    <edge id=":1005_9" function="internal">
        <lane id=":1005_9_0" index="0" speed="3.65" length="3.23" shape="645.66,722.04 644.91,722.53 644.07,722.22 643.14,721.11"/>
    </edge>
    <edge id=":1005_6" function="internal">
        <lane id=":1005_6_0" index="0" speed="13.89" length="27.74" shape="641.23,748.74 642.11,743.07 642.84,734.97 643.24,726.84 643.14,721.11"/>
    </edge>
    <edge id=":1005_7" function="internal">
        <lane id=":1005_7_0" index="0" speed="9.06" length="3.14" shape="641.23,748.74 642.42,745.83"/>
    </edge>
    <edge id=":1005_8" function="internal">
        <lane id=":1005_8_0" index="0" speed="3.66" length="1.45" shape="641.23,748.74 642.18,747.64"/>
    </edge>
    <edge id=":1005_10" function="internal">
        <lane id=":1005_10_0" index="0" speed="9.06" length="20.93" shape="642.42,745.83 643.79,742.50 647.63,739.53 652.76,739.82 659.17,743.39"/>
    </edge>
    <edge id=":1005_11" function="internal">
        <lane id=":1005_11_0" index="0" speed="3.66" length="3.25" shape="642.18,747.64 643.03,747.34 643.78,747.84 644.43,749.14"/>
    </edge>
    <edge id=":1131_0" function="internal">
        <lane id=":1131_0_0" index="0" speed="13.89" length="30.35" shape="588.86,803.91 582.87,805.27 573.99,806.86 565.08,808.36 559.02,809.42"/>
    </edge>
    <edge id=":1131_1" function="internal">
        <lane id=":1131_1_0" index="0" speed="13.89" length="7.03" shape="588.86,803.91 582.57,804.84 581.90,804.75"/>
    </edge>
    <edge id=":1131_2" function="internal">
        <lane id=":1131_2_0" index="0" speed="3.66" length="1.45" shape="588.86,803.91 587.52,803.35"/>
    </edge>
    <edge id=":1131_9" function="internal">
        <lane id=":1131_9_0" index="0" speed="13.89" length="23.39" shape="581.90,804.75 575.74,803.87 568.37,800.98 560.46,796.19"/>
    </edge>
    <edge id=":1131_10" function="internal">
        <lane id=":1131_10_0" index="0" speed="3.66" length="3.25" shape="587.52,803.35 586.97,802.63 587.22,801.77 588.25,800.75"/>
    </edge>
    <edge id=":1131_3" function="internal">
        <lane id=":1131_3_0" index="0" speed="13.89" length="28.05" shape="562.11,793.43 569.46,797.91 576.27,800.62 582.53,801.57 588.25,800.75"/>
    </edge>
    <edge id=":1131_4" function="internal">
        <lane id=":1131_4_0" index="0" speed="7.84" length="21.45" shape="562.11,793.43 565.99,797.87 566.67,802.71 564.29,806.91 559.02,809.42"/>
    </edge>
    <edge id=":1131_5" function="internal">
        <lane id=":1131_5_0" index="0" speed="3.65" length="4.69" shape="562.11,793.43 562.73,794.74 562.66,795.63 561.91,796.11 560.46,796.19"/>
    </edge>
    <edge id=":1131_6" function="internal">
        <lane id=":1131_6_0" index="0" speed="6.90" length="16.23" shape="558.57,806.25 563.42,804.67 565.35,802.47 564.36,799.64 560.46,796.19"/>
    </edge>
    <edge id=":1131_7" function="internal">
        <lane id=":1131_7_0" index="0" speed="13.89" length="30.19" shape="558.57,806.25 564.61,805.19 573.46,803.69 582.29,802.10 588.25,800.75"/>
    </edge>
    <edge id=":1131_8" function="internal">
        <lane id=":1131_8_0" index="0" speed="3.65" length="1.44" shape="558.57,806.25 559.87,806.88"/>
    </edge>
    <edge id=":1131_11" function="internal">
        <lane id=":1131_11_0" index="0" speed="3.65" length="3.24" shape="559.87,806.88 560.38,807.61 560.10,808.46 559.02,809.42"/>
    </edge>
    <edge id=":121_0" function="internal">
        <lane id=":121_0_0" index="0" speed="9.15" length="21.56" shape="1342.82,488.58 1336.59,485.80 1331.54,485.46 1327.68,487.57 1325.00,492.12"/>
    </edge>
    <edge id=":121_1" function="internal">
        <lane id=":121_1_0" index="0" speed="13.89" length="30.46" shape="1342.82,488.58 1337.35,485.73 1329.19,481.79 1320.95,477.99 1315.29,475.56"/>
    </edge>
    <edge id=":121_2" function="internal">
        <lane id=":121_2_0" index="0" speed="8.69" length="4.05" shape="1342.82,488.58 1339.61,486.10"/>
    </edge>
    <edge id=":121_3" function="internal">
        <lane id=":121_3_0" index="0" speed="3.65" length="1.44" shape="1342.82,488.58 1342.11,487.32"/>
    </edge>
    <edge id=":121_16" function="internal">
        <lane id=":121_16_0" index="0" speed="8.69" length="20.97" shape="1339.61,486.10 1336.79,483.92 1335.00,479.48 1337.44,475.29 1344.12,471.33"/>
    </edge>
    <edge id=":121_17" function="internal">
        <lane id=":121_17_0" index="0" speed="3.65" length="3.24" shape="1342.11,487.32 1342.11,486.43 1342.83,485.90 1344.27,485.73"/>
    </edge>
    <edge id=":121_4" function="internal">
        <lane id=":121_4_0" index="0" speed="7.16" length="16.48" shape="1345.17,474.37 1340.76,476.98 1339.14,479.74 1340.31,482.66 1344.27,485.73"/>
    </edge>
    <edge id=":121_5" function="internal">
        <lane id=":121_5_0" index="0" speed="13.89" length="27.57" shape="1345.17,474.37 1337.79,478.15 1331.97,482.37 1327.70,487.03 1325.00,492.12"/>
    </edge>
    <edge id=":121_6" function="internal">
        <lane id=":121_6_0" index="0" speed="13.89" length="30.11" shape="1345.17,474.37 1339.22,475.65 1330.26,476.38 1321.28,476.41 1315.29,475.56"/>
    </edge>
    <edge id=":121_7" function="internal">
        <lane id=":121_7_0" index="0" speed="3.65" length="4.69" shape="1345.17,474.37 1343.77,474.00 1343.13,473.37 1343.25,472.48 1344.12,471.33"/>
    </edge>
    <edge id=":121_8" function="internal">
        <lane id=":121_8_0" index="0" speed="13.89" length="27.93" shape="1316.44,472.57 1322.09,473.41 1330.31,473.37 1338.52,472.62 1344.12,471.33"/>
    </edge>
    <edge id=":121_9" function="internal">
        <lane id=":121_9_0" index="0" speed="13.89" length="30.79" shape="1316.44,472.57 1322.15,475.03 1330.49,478.87 1338.76,482.85 1344.27,485.73"/>
    </edge>
    <edge id=":121_10" function="internal">
        <lane id=":121_10_0" index="0" speed="10.38" length="6.40" shape="1316.44,472.57 1322.01,475.71"/>
    </edge>
    <edge id=":121_11" function="internal">
        <lane id=":121_11_0" index="0" speed="3.65" length="1.44" shape="1316.44,472.57 1317.27,473.75"/>
    </edge>
    <edge id=":121_18" function="internal">
        <lane id=":121_18_0" index="0" speed="10.38" length="17.84" shape="1322.01,475.71 1322.12,475.77 1325.44,480.09 1326.40,485.54 1325.00,492.12"/>
    </edge>
    <edge id=":121_19" function="internal">
        <lane id=":121_19_0" index="0" speed="3.65" length="3.23" shape="1317.27,473.75 1317.36,474.64 1316.70,475.24 1315.29,475.56"/>
    </edge>
    <edge id=":121_12" function="internal">
        <lane id=":121_12_0" index="0" speed="9.28" length="19.15" shape="1321.99,491.03 1323.11,485.82 1322.37,481.50 1319.76,478.08 1315.29,475.56"/>
    </edge>
    <edge id=":121_13" function="internal">
        <lane id=":121_13_0" index="0" speed="13.89" length="30.41" shape="1321.99,491.03 1324.99,485.33 1329.68,480.15 1336.06,475.48 1344.12,471.33"/>
    </edge>
    <edge id=":121_14" function="internal">
        <lane id=":121_14_0" index="0" speed="10.24" length="27.27" shape="1321.99,491.03 1325.44,485.01 1330.31,482.12 1336.58,482.36 1344.27,485.73"/>
    </edge>
    <edge id=":121_15" function="internal">
        <lane id=":121_15_0" index="0" speed="3.65" length="4.67" shape="1321.99,491.03 1323.15,490.18 1324.04,490.07 1324.66,490.72 1325.00,492.12"/>
    </edge>
    <edge id=":1370_0" function="internal">
        <lane id=":1370_0_0" index="0" speed="13.89" length="29.04" shape="633.00,279.05 627.09,278.85 618.58,277.70 610.13,276.13 604.38,274.62"/>
    </edge>
    <edge id=":1370_1" function="internal">
        <lane id=":1370_1_0" index="0" speed="10.95" length="8.15" shape="633.00,279.05 626.37,278.76 625.02,278.08"/>
    </edge>
    <edge id=":1370_2" function="internal">
        <lane id=":1370_2_0" index="0" speed="3.65" length="1.44" shape="633.00,279.05 631.67,278.48"/>
    </edge>
    <edge id=":1370_9" function="internal">
        <lane id=":1370_9_0" index="0" speed="10.95" length="17.95" shape="625.02,278.08 621.21,276.17 617.49,271.28 615.23,264.08"/>
    </edge>
    <edge id=":1370_10" function="internal">
        <lane id=":1370_10_0" index="0" speed="3.65" length="3.24" shape="631.67,278.48 631.14,277.76 631.39,276.90 632.43,275.90"/>
    </edge>
    <edge id=":1370_3" function="internal">
        <lane id=":1370_3_0" index="0" speed="9.87" length="21.03" shape="618.38,263.50 620.20,269.43 623.15,273.47 627.23,275.63 632.43,275.90"/>
    </edge>
    <edge id=":1370_4" function="internal">
        <lane id=":1370_4_0" index="0" speed="8.81" length="24.52" shape="618.38,263.50 618.70,270.74 616.48,275.01 611.71,276.30 604.38,274.62"/>
    </edge>
    <edge id=":1370_5" function="internal">
        <lane id=":1370_5_0" index="0" speed="3.65" length="4.67" shape="618.38,263.50 617.81,264.83 617.09,265.37 616.23,265.12 615.23,264.08"/>
    </edge>
    <edge id=":1370_6" function="internal">
        <lane id=":1370_6_0" index="0" speed="7.38" length="16.77" shape="605.66,271.68 610.67,272.83 613.93,271.95 615.45,269.03 615.23,264.08"/>
    </edge>
    <edge id=":1370_7" function="internal">
        <lane id=":1370_7_0" index="0" speed="13.89" length="27.19" shape="605.66,271.68 611.12,273.15 618.94,274.66 626.81,275.73 632.43,275.90"/>
    </edge>
    <edge id=":1370_8" function="internal">
        <lane id=":1370_8_0" index="0" speed="3.65" length="1.30" shape="605.66,271.68 606.36,272.78"/>
    </edge>
    <edge id=":1370_11" function="internal">
        <lane id=":1370_11_0" index="0" speed="3.65" length="3.38" shape="606.36,272.78 606.44,272.90 606.49,273.79 605.80,274.37 604.38,274.62"/>
    </edge>
    <edge id=":1381_0" function="internal">
        <lane id=":1381_0_0" index="0" speed="13.89" length="30.07" shape="1432.88,840.75 1431.14,834.90 1428.34,826.43 1425.46,817.97 1423.46,812.20"/>
    </edge>
    <edge id=":1381_1" function="internal">
        <lane id=":1381_1_0" index="0" speed="8.53" length="4.26" shape="1432.88,840.75 1432.38,836.52"/>
    </edge>
    <edge id=":1381_2" function="internal">
        <lane id=":1381_2_0" index="0" speed="3.66" length="1.45" shape="1432.88,840.75 1433.22,839.34"/>
    </edge>
    <edge id=":1381_9" function="internal">
        <lane id=":1381_9_0" index="0" speed="8.53" length="20.46" shape="1432.38,836.52 1431.97,833.14 1433.81,828.88 1438.41,827.94 1445.75,830.35"/>
    </edge>
    <edge id=":1381_10" function="internal">
        <lane id=":1381_10_0" index="0" speed="3.66" length="3.25" shape="1433.22,839.34 1433.84,838.68 1434.73,838.78 1435.90,839.64"/>
    </edge>
    <edge id=":1381_3" function="internal">
        <lane id=":1381_3_0" index="0" speed="6.91" length="15.67" shape="1444.12,833.12 1439.45,831.58 1436.52,832.16 1435.34,834.84 1435.90,839.64"/>
    </edge>
    <edge id=":1381_4" function="internal">
        <lane id=":1381_4_0" index="0" speed="13.89" length="30.18" shape="1444.12,833.12 1436.85,829.02 1430.98,824.17 1426.52,818.56 1423.46,812.20"/>
    </edge>
    <edge id=":1381_5" function="internal">
        <lane id=":1381_5_0" index="0" speed="3.66" length="4.69" shape="1444.12,833.12 1443.49,831.82 1443.55,830.92 1444.31,830.43 1445.75,830.35"/>
    </edge>
    <edge id=":1381_6" function="internal">
        <lane id=":1381_6_0" index="0" speed="13.89" length="27.92" shape="1426.48,811.15 1429.28,816.92 1433.43,822.04 1438.92,826.52 1445.75,830.35"/>
    </edge>
    <edge id=":1381_7" function="internal">
        <lane id=":1381_7_0" index="0" speed="13.89" length="30.01" shape="1426.48,811.15 1428.48,816.91 1431.36,825.34 1434.16,833.80 1435.90,839.64"/>
    </edge>
    <edge id=":1381_8" function="internal">
        <lane id=":1381_8_0" index="0" speed="3.65" length="1.44" shape="1426.48,811.15 1426.12,812.54"/>
    </edge>
    <edge id=":1381_11" function="internal">
        <lane id=":1381_11_0" index="0" speed="3.65" length="3.23" shape="1426.12,812.54 1425.50,813.19 1424.61,813.07 1423.46,812.20"/>
    </edge>
    <edge id=":1396_0" function="internal">
        <lane id=":1396_0_0" index="0" speed="13.89" length="21.47" shape="422.55,599.27 420.58,593.79 417.83,589.19 414.29,585.49 409.97,582.67"/>
    </edge>
    <edge id=":1396_1" function="internal">
        <lane id=":1396_1_0" index="0" speed="10.24" length="23.59" shape="422.55,599.27 421.79,592.87 423.25,587.72 426.92,583.84 432.82,581.23"/>
    </edge>
    <edge id=":1396_2" function="internal">
        <lane id=":1396_2_0" index="0" speed="3.65" length="4.67" shape="422.55,599.27 423.02,597.91 423.69,597.31 424.56,597.50 425.65,598.45"/>
    </edge>
    <edge id=":1396_3" function="internal">
        <lane id=":1396_3_0" index="0" speed="9.11" length="18.49" shape="433.69,584.31 429.07,586.36 426.19,589.40 425.05,593.43 425.65,598.45"/>
    </edge>
    <edge id=":1396_4" function="internal">
        <lane id=":1396_4_0" index="0" speed="13.89" length="24.00" shape="433.69,584.31 428.58,584.94 421.70,584.84 414.88,584.07 409.97,582.67"/>
    </edge>
    <edge id=":1396_5" function="internal">
        <lane id=":1396_5_0" index="0" speed="3.65" length="1.44" shape="433.69,584.31 432.32,583.86"/>
    </edge>
    <edge id=":1396_9" function="internal">
        <lane id=":1396_9_0" index="0" speed="3.65" length="3.23" shape="432.32,583.86 431.72,583.20 431.88,582.32 432.82,581.23"/>
    </edge>
    <edge id=":1396_6" function="internal">
        <lane id=":1396_6_0" index="0" speed="13.89" length="21.70" shape="411.40,579.82 415.96,581.18 421.98,581.87 428.07,581.90 432.82,581.23"/>
    </edge>
    <edge id=":1396_7" function="internal">
        <lane id=":1396_7_0" index="0" speed="13.89" length="2.32" shape="411.40,579.82 413.35,581.08"/>
    </edge>
    <edge id=":1396_8" function="internal">
        <lane id=":1396_8_0" index="0" speed="3.65" length="1.26" shape="411.40,579.82 412.03,580.91"/>
    </edge>
    <edge id=":1396_10" function="internal">
        <lane id=":1396_10_0" index="0" speed="13.89" length="21.85" shape="413.35,581.08 416.31,583.00 420.32,587.17 423.43,592.32 425.65,598.45"/>
    </edge>
    <edge id=":1396_11" function="internal">
        <lane id=":1396_11_0" index="0" speed="3.65" length="3.41" shape="412.03,580.91 412.12,581.07 412.11,581.96 411.40,582.50 409.97,582.67"/>
    </edge>
    <edge id=":1421_0" function="internal">
        <lane id=":1421_0_0" index="0" speed="13.89" length="0.34" shape="433.36,263.41 433.26,263.43 433.19,263.45 433.13,263.47 433.03,263.51"/>
    </edge>
    <edge id=":1421_1" function="internal">
        <lane id=":1421_1_0" index="0" speed="13.89" length="1.02" shape="431.69,260.61 431.96,260.49 432.16,260.41 432.35,260.35 432.65,260.28"/>
    </edge>
    <edge id=":145_0" function="internal">
        <lane id=":145_0_0" index="0" speed="13.89" length="44.11" shape="991.19,592.96 983.47,595.74 970.16,599.22 956.71,602.35 948.56,604.11"/>
    </edge>
    <edge id=":145_1" function="internal">
        <lane id=":145_1_0" index="0" speed="13.89" length="15.13" shape="991.19,592.96 983.83,596.14 976.76,596.94"/>
    </edge>
    <edge id=":145_2" function="internal">
        <lane id=":145_2_0" index="0" speed="3.65" length="1.44" shape="991.19,592.96 989.75,592.97"/>
    </edge>
    <edge id=":145_9" function="internal">
        <lane id=":145_9_0" index="0" speed="13.89" length="28.61" shape="976.76,596.94 974.27,597.22 962.51,596.21 948.55,593.09"/>
    </edge>
    <edge id=":145_10" function="internal">
        <lane id=":145_10_0" index="0" speed="3.65" length="3.23" shape="989.75,592.97 988.97,592.53 988.85,591.64 989.40,590.31"/>
    </edge>
    <edge id=":145_3" function="internal">
        <lane id=":145_3_0" index="0" speed="13.89" length="41.35" shape="949.06,589.91 962.47,592.95 973.66,594.02 982.64,593.14 989.40,590.31"/>
    </edge>
    <edge id=":145_4" function="internal">
        <lane id=":145_4_0" index="0" speed="6.98" length="19.42" shape="949.06,589.91 953.28,592.80 954.56,597.22 952.97,601.54 948.56,604.11"/>
    </edge>
    <edge id=":145_5" function="internal">
        <lane id=":145_5_0" index="0" speed="3.66" length="4.70" shape="949.06,589.91 950.13,590.90 950.40,591.76 949.87,592.49 948.55,593.09"/>
    </edge>
    <edge id=":145_6" function="internal">
        <lane id=":145_6_0" index="0" speed="6.84" length="18.62" shape="948.27,600.90 954.51,599.18 956.64,597.30 954.65,595.27 948.55,593.09"/>
    </edge>
    <edge id=":145_7" function="internal">
        <lane id=":145_7_0" index="0" speed="13.89" length="42.52" shape="948.27,600.90 956.19,599.23 969.12,596.29 981.92,593.00 989.40,590.31"/>
    </edge>
    <edge id=":145_8" function="internal">
        <lane id=":145_8_0" index="0" speed="3.66" length="1.34" shape="948.27,600.90 949.45,601.54"/>
    </edge>
    <edge id=":145_11" function="internal">
        <lane id=":145_11_0" index="0" speed="3.66" length="3.36" shape="949.45,601.54 949.55,601.60 950.02,602.36 949.69,603.20 948.56,604.11"/>
    </edge>
    <edge id=":153_0" function="internal">
        <lane id=":153_0_0" index="0" speed="9.17" length="19.47" shape="1163.85,353.75 1160.26,349.67 1156.30,347.76 1151.96,348.00 1147.25,350.41"/>
    </edge>
    <edge id=":153_1" function="internal">
        <lane id=":153_1_0" index="0" speed="13.89" length="26.48" shape="1163.85,353.75 1149.04,331.80"/>
    </edge>
    <edge id=":153_2" function="internal">
        <lane id=":153_2_0" index="0" speed="3.65" length="1.44" shape="1163.85,353.75 1163.86,352.31"/>
    </edge>
    <edge id=":153_9" function="internal">
        <lane id=":153_9_0" index="0" speed="3.65" length="3.23" shape="1163.86,352.31 1164.31,351.54 1165.19,351.43 1166.52,351.99"/>
    </edge>
    <edge id=":153_3" function="internal">
        <lane id=":153_3_0" index="0" speed="13.89" length="26.61" shape="1151.64,329.93 1166.52,351.99"/>
    </edge>
    <edge id=":153_4" function="internal">
        <lane id=":153_4_0" index="0" speed="10.40" length="4.08" shape="1151.64,329.93 1153.29,333.65"/>
    </edge>
    <edge id=":153_5" function="internal">
        <lane id=":153_5_0" index="0" speed="3.65" length="1.44" shape="1151.64,329.93 1151.70,331.37"/>
    </edge>
    <edge id=":153_10" function="internal">
        <lane id=":153_10_0" index="0" speed="10.40" length="19.52" shape="1153.29,333.65 1154.20,335.70 1154.32,341.04 1152.00,345.95 1147.25,350.41"/>
    </edge>
    <edge id=":153_11" function="internal">
        <lane id=":153_11_0" index="0" speed="3.65" length="3.24" shape="1151.70,331.37 1151.28,332.16 1150.39,332.31 1149.04,331.80"/>
    </edge>
    <edge id=":153_6" function="internal">
        <lane id=":153_6_0" index="0" speed="9.19" length="18.23" shape="1145.65,347.62 1149.32,344.17 1151.11,340.39 1151.01,336.26 1149.04,331.80"/>
    </edge>
    <edge id=":153_7" function="internal">
        <lane id=":153_7_0" index="0" speed="10.23" length="24.52" shape="1145.65,347.62 1151.55,344.63 1156.99,344.36 1161.98,346.81 1166.52,351.99"/>
    </edge>
    <edge id=":153_8" function="internal">
        <lane id=":153_8_0" index="0" speed="3.66" length="4.70" shape="1145.65,347.62 1147.09,347.72 1147.84,348.22 1147.89,349.11 1147.25,350.41"/>
    </edge>
    <edge id=":1531_0" function="internal">
        <lane id=":1531_0_0" index="0" speed="3.65" length="4.67" shape="209.47,1006.43 208.49,1007.49 207.64,1007.76 206.91,1007.24 206.31,1005.93"/>
    </edge>
    <edge id=":1551_0" function="internal">
        <lane id=":1551_0_0" index="0" speed="3.65" length="4.67" shape="458.98,641.01 459.52,639.67 460.22,639.11 461.09,639.34 462.12,640.35"/>
    </edge>
    <edge id=":1555_0" function="internal">
        <lane id=":1555_0_0" index="0" speed="3.65" length="4.67" shape="1452.69,682.33 1454.08,681.93 1454.95,682.13 1455.30,682.95 1455.15,684.39"/>
    </edge>
    <edge id=":1559_0" function="internal">
        <lane id=":1559_0_0" index="0" speed="3.65" length="4.67" shape="1636.04,822.26 1637.48,822.36 1638.22,822.86 1638.27,823.75 1637.62,825.04"/>
    </edge>
    <edge id=":157_0" function="internal">
        <lane id=":157_0_0" index="0" speed="6.08" length="8.97" shape="1405.29,554.99 1406.01,557.42 1405.70,559.35 1404.36,560.77 1402.00,561.68"/>
    </edge>
    <edge id=":157_1" function="internal">
        <lane id=":157_1_0" index="0" speed="3.91" length="2.99" shape="1401.28,558.56 1402.07,558.25 1402.52,557.78 1402.62,557.14 1402.38,556.33"/>
    </edge>
    <edge id=":1593_0" function="internal">
        <lane id=":1593_0_0" index="0" speed="3.65" length="4.67" shape="1041.87,513.51 1040.78,514.45 1039.90,514.62 1039.24,514.02 1038.79,512.65"/>
    </edge>
    <edge id=":1597_0" function="internal">
        <lane id=":1597_0_0" index="0" speed="6.11" length="6.80" shape="365.71,791.80 364.89,790.17 364.71,788.60 365.18,787.10 366.29,785.66"/>
    </edge>
    <edge id=":1597_1" function="internal">
        <lane id=":1597_1_0" index="0" speed="3.92" length="2.27" shape="368.54,787.94 368.17,788.42 368.01,788.92 368.07,789.44 368.34,789.98"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" speed="13.89" length="22.24" shape="1191.32,627.94 1189.52,623.41 1186.59,617.88 1183.24,612.60 1180.17,608.84"/>
    </edge>
    <edge id=":16_1" function="internal">
        <lane id=":16_1_0" index="0" speed="10.25" length="2.82" shape="1191.32,627.94 1190.95,625.15"/>
    </edge>
    <edge id=":16_2" function="internal">
        <lane id=":16_2_0" index="0" speed="3.65" length="1.33" shape="1191.32,627.94 1191.73,626.68"/>
    </edge>
    <edge id=":16_9" function="internal">
        <lane id=":16_9_0" index="0" speed="10.25" length="20.04" shape="1190.95,625.15 1190.50,621.78 1191.79,616.73 1195.20,612.78 1200.73,609.95"/>
    </edge>
    <edge id=":16_10" function="internal">
        <lane id=":16_10_0" index="0" speed="3.65" length="3.35" shape="1191.73,626.68 1191.77,626.57 1192.43,625.96 1193.31,626.13 1194.40,627.07"/>
    </edge>
    <edge id=":16_3" function="internal">
        <lane id=":16_3_0" index="0" speed="9.12" length="17.91" shape="1201.78,612.97 1197.44,615.20 1194.77,618.29 1193.76,622.25 1194.40,627.07"/>
    </edge>
    <edge id=":16_4" function="internal">
        <lane id=":16_4_0" index="0" speed="12.56" length="23.22" shape="1201.78,612.97 1195.67,614.36 1190.04,614.13 1184.87,612.29 1180.17,608.84"/>
    </edge>
    <edge id=":16_5" function="internal">
        <lane id=":16_5_0" index="0" speed="3.65" length="4.67" shape="1201.78,612.97 1200.38,612.61 1199.74,611.99 1199.86,611.10 1200.73,609.95"/>
    </edge>
    <edge id=":16_6" function="internal">
        <lane id=":16_6_0" index="0" speed="11.60" length="19.71" shape="1182.37,606.52 1186.34,609.43 1190.73,610.97 1195.52,611.14 1200.73,609.95"/>
    </edge>
    <edge id=":16_7" function="internal">
        <lane id=":16_7_0" index="0" speed="13.89" length="23.93" shape="1182.37,606.52 1185.59,610.51 1189.24,616.29 1192.46,622.32 1194.40,627.07"/>
    </edge>
    <edge id=":16_8" function="internal">
        <lane id=":16_8_0" index="0" speed="3.65" length="1.44" shape="1182.37,606.52 1182.69,607.93"/>
    </edge>
    <edge id=":16_11" function="internal">
        <lane id=":16_11_0" index="0" speed="3.65" length="3.23" shape="1182.69,607.93 1182.43,608.78 1181.59,609.09 1180.17,608.84"/>
    </edge>
    <edge id=":1603_0" function="internal">
        <lane id=":1603_0_0" index="0" speed="13.89" length="25.33" shape="314.66,445.06 313.34,439.19 310.71,433.77 306.76,428.80 301.49,424.30"/>
    </edge>
    <edge id=":1603_1" function="internal">
        <lane id=":1603_1_0" index="0" speed="13.89" length="27.87" shape="314.66,445.06 314.37,439.31 314.27,431.14 314.33,422.97 314.53,417.21"/>
    </edge>
    <edge id=":1603_2" function="internal">
        <lane id=":1603_2_0" index="0" speed="3.65" length="1.44" shape="314.66,445.06 315.33,443.78"/>
    </edge>
    <edge id=":1603_9" function="internal">
        <lane id=":1603_9_0" index="0" speed="3.65" length="3.23" shape="315.33,443.78 316.08,443.30 316.92,443.61 317.84,444.72"/>
    </edge>
    <edge id=":1603_3" function="internal">
        <lane id=":1603_3_0" index="0" speed="13.89" length="27.32" shape="317.72,417.42 317.53,423.09 317.46,431.08 317.55,439.06 317.84,444.72"/>
    </edge>
    <edge id=":1603_4" function="internal">
        <lane id=":1603_4_0" index="0" speed="8.75" length="4.24" shape="317.72,417.42 316.87,421.57"/>
    </edge>
    <edge id=":1603_5" function="internal">
        <lane id=":1603_5_0" index="0" speed="3.65" length="1.44" shape="317.72,417.42 316.84,418.56"/>
    </edge>
    <edge id=":1603_10" function="internal">
        <lane id=":1603_10_0" index="0" speed="8.75" length="20.26" shape="316.87,421.57 316.27,424.50 313.08,428.01 308.15,427.94 301.49,424.30"/>
    </edge>
    <edge id=":1603_11" function="internal">
        <lane id=":1603_11_0" index="0" speed="3.65" length="3.23" shape="316.84,418.56 316.02,418.91 315.25,418.46 314.53,417.21"/>
    </edge>
    <edge id=":1603_6" function="internal">
        <lane id=":1603_6_0" index="0" speed="7.28" length="16.53" shape="303.58,421.87 308.07,424.32 311.40,424.36 313.55,421.99 314.53,417.21"/>
    </edge>
    <edge id=":1603_7" function="internal">
        <lane id=":1603_7_0" index="0" speed="13.89" length="27.75" shape="303.58,421.87 309.27,426.75 313.55,432.19 316.40,438.18 317.84,444.72"/>
    </edge>
    <edge id=":1603_8" function="internal">
        <lane id=":1603_8_0" index="0" speed="3.65" length="4.69" shape="303.58,421.87 303.97,423.26 303.75,424.13 302.92,424.48 301.49,424.30"/>
    </edge>
    <edge id=":177_0" function="internal">
        <lane id=":177_0_0" index="0" speed="7.79" length="2.41" shape="1450.83,359.07 1450.92,359.77 1450.92,360.26 1450.82,360.74 1450.58,361.42"/>
    </edge>
    <edge id=":177_1" function="internal">
        <lane id=":177_1_0" index="0" speed="13.89" length="0.80" shape="1447.58,360.31 1447.66,360.09 1447.69,359.93 1447.69,359.76 1447.66,359.53"/>
    </edge>
    <edge id=":179_0" function="internal">
        <lane id=":179_0_0" index="0" speed="9.03" length="19.72" shape="814.41,448.10 812.67,442.51 809.83,438.97 805.87,437.48 800.81,438.04"/>
    </edge>
    <edge id=":179_1" function="internal">
        <lane id=":179_1_0" index="0" speed="9.56" length="23.69" shape="814.41,448.10 814.27,441.68 816.46,437.13 821.00,434.44 827.89,433.61"/>
    </edge>
    <edge id=":179_2" function="internal">
        <lane id=":179_2_0" index="0" speed="3.65" length="4.67" shape="814.41,448.10 814.99,446.78 815.70,446.24 816.56,446.50 817.56,447.54"/>
    </edge>
    <edge id=":179_3" function="internal">
        <lane id=":179_3_0" index="0" speed="8.29" length="17.52" shape="827.50,436.80 822.42,437.42 819.07,439.41 817.45,442.78 817.56,447.54"/>
    </edge>
    <edge id=":179_4" function="internal">
        <lane id=":179_4_0" index="0" speed="13.89" length="26.76" shape="827.50,436.80 821.90,436.78 814.09,436.89 806.31,437.26 800.81,438.04"/>
    </edge>
    <edge id=":179_5" function="internal">
        <lane id=":179_5_0" index="0" speed="3.66" length="1.35" shape="827.50,436.80 826.48,435.93"/>
    </edge>
    <edge id=":179_9" function="internal">
        <lane id=":179_9_0" index="0" speed="3.66" length="3.35" shape="826.48,435.93 826.40,435.86 826.10,435.02 826.59,434.26 827.89,433.61"/>
    </edge>
    <edge id=":179_6" function="internal">
        <lane id=":179_6_0" index="0" speed="13.89" length="27.76" shape="800.19,434.89 805.84,434.11 813.97,433.72 822.13,433.59 827.89,433.61"/>
    </edge>
    <edge id=":179_7" function="internal">
        <lane id=":179_7_0" index="0" speed="10.12" length="7.77" shape="800.19,434.89 806.67,434.16 807.84,434.59"/>
    </edge>
    <edge id=":179_8" function="internal">
        <lane id=":179_8_0" index="0" speed="3.65" length="1.45" shape="800.19,434.89 801.52,435.44"/>
    </edge>
    <edge id=":179_10" function="internal">
        <lane id=":179_10_0" index="0" speed="10.12" length="17.28" shape="807.84,434.59 811.72,436.03 815.35,440.48 817.56,447.54"/>
    </edge>
    <edge id=":179_11" function="internal">
        <lane id=":179_11_0" index="0" speed="3.65" length="3.24" shape="801.52,435.44 802.07,436.15 801.83,437.02 800.81,438.04"/>
    </edge>
    <edge id=":1829_0" function="internal">
        <lane id=":1829_0_0" index="0" speed="10.05" length="20.14" shape="1345.69,165.71 1340.96,162.61 1336.34,161.44 1331.84,162.22 1327.45,164.93"/>
    </edge>
    <edge id=":1829_1" function="internal">
        <lane id=":1829_1_0" index="0" speed="9.81" length="24.00" shape="1345.69,165.71 1341.39,160.77 1339.98,155.73 1341.46,150.57 1345.84,145.31"/>
    </edge>
    <edge id=":1829_2" function="internal">
        <lane id=":1829_2_0" index="0" speed="3.65" length="4.67" shape="1345.69,165.71 1345.30,164.33 1345.51,163.46 1346.33,163.11 1347.76,163.27"/>
    </edge>
    <edge id=":1829_3" function="internal">
        <lane id=":1829_3_0" index="0" speed="8.60" length="18.15" shape="1347.81,147.84 1344.52,151.81 1343.41,155.71 1344.49,159.53 1347.76,163.27"/>
    </edge>
    <edge id=":1829_4" function="internal">
        <lane id=":1829_4_0" index="0" speed="13.89" length="26.57" shape="1347.81,147.84 1327.45,164.93"/>
    </edge>
    <edge id=":1829_5" function="internal">
        <lane id=":1829_5_0" index="0" speed="3.65" length="1.45" shape="1347.81,147.84 1346.37,147.95"/>
    </edge>
    <edge id=":1829_9" function="internal">
        <lane id=":1829_9_0" index="0" speed="3.65" length="3.24" shape="1346.37,147.95 1345.56,147.56 1345.38,146.68 1345.84,145.31"/>
    </edge>
    <edge id=":1829_6" function="internal">
        <lane id=":1829_6_0" index="0" speed="13.89" length="26.71" shape="1325.38,162.49 1345.84,145.31"/>
    </edge>
    <edge id=":1829_7" function="internal">
        <lane id=":1829_7_0" index="0" speed="11.09" length="5.01" shape="1325.38,162.49 1329.64,159.84"/>
    </edge>
    <edge id=":1829_8" function="internal">
        <lane id=":1829_8_0" index="0" speed="3.65" length="1.44" shape="1325.38,162.49 1326.81,162.32"/>
    </edge>
    <edge id=":1829_10" function="internal">
        <lane id=":1829_10_0" index="0" speed="11.09" length="19.71" shape="1329.64,159.84 1330.80,159.12 1336.34,158.13 1342.00,159.51 1347.76,163.27"/>
    </edge>
    <edge id=":1829_11" function="internal">
        <lane id=":1829_11_0" index="0" speed="3.65" length="3.23" shape="1326.81,162.32 1327.64,162.67 1327.85,163.54 1327.45,164.93"/>
    </edge>
    <edge id=":1831_0" function="internal">
        <lane id=":1831_0_0" index="0" speed="3.65" length="4.67" shape="1029.28,160.61 1029.57,159.19 1030.16,158.53 1031.06,158.60 1032.24,159.41"/>
    </edge>
    <edge id=":187_0" function="internal">
        <lane id=":187_0_0" index="0" speed="7.37" length="17.11" shape="833.29,736.18 831.46,731.39 828.88,729.30 825.54,729.92 821.46,733.25"/>
    </edge>
    <edge id=":187_1" function="internal">
        <lane id=":187_1_0" index="0" speed="13.89" length="27.64" shape="833.29,736.18 831.03,730.93 826.87,723.93 822.12,717.34 818.13,713.34"/>
    </edge>
    <edge id=":187_2" function="internal">
        <lane id=":187_2_0" index="0" speed="13.89" length="30.80" shape="833.29,736.18 832.65,730.00 832.47,720.79 832.78,711.60 833.61,705.47"/>
    </edge>
    <edge id=":187_3" function="internal">
        <lane id=":187_3_0" index="0" speed="3.65" length="4.67" shape="833.29,736.18 833.80,734.83 834.48,734.25 835.35,734.46 836.41,735.44"/>
    </edge>
    <edge id=":187_4" function="internal">
        <lane id=":187_4_0" index="0" speed="13.89" length="29.13" shape="836.67,706.41 835.85,712.28 835.56,720.89 835.76,729.52 836.41,735.44"/>
    </edge>
    <edge id=":187_5" function="internal">
        <lane id=":187_5_0" index="0" speed="13.89" length="30.92" shape="836.67,706.41 834.16,712.11 829.81,720.27 825.08,728.20 821.46,733.25"/>
    </edge>
    <edge id=":187_6" function="internal">
        <lane id=":187_6_0" index="0" speed="9.45" length="8.02" shape="836.67,706.41 833.72,712.67 832.87,713.35"/>
    </edge>
    <edge id=":187_7" function="internal">
        <lane id=":187_7_0" index="0" speed="3.65" length="1.44" shape="836.67,706.41 835.55,707.32"/>
    </edge>
    <edge id=":187_16" function="internal">
        <lane id=":187_16_0" index="0" speed="9.45" length="16.23" shape="832.87,713.35 829.65,715.91 824.45,716.13 818.13,713.34"/>
    </edge>
    <edge id=":187_17" function="internal">
        <lane id=":187_17_0" index="0" speed="3.65" length="3.23" shape="835.55,707.32 834.67,707.47 834.02,706.85 833.61,705.47"/>
    </edge>
    <edge id=":187_8" function="internal">
        <lane id=":187_8_0" index="0" speed="8.22" length="18.03" shape="819.82,710.62 824.53,712.70 828.39,712.54 831.42,710.13 833.61,705.47"/>
    </edge>
    <edge id=":187_9" function="internal">
        <lane id=":187_9_0" index="0" speed="13.89" length="30.05" shape="819.82,710.62 824.04,714.93 829.27,722.20 833.93,729.88 836.41,735.44"/>
    </edge>
    <edge id=":187_10" function="internal">
        <lane id=":187_10_0" index="0" speed="10.17" length="27.25" shape="819.82,710.62 825.38,715.45 827.50,720.83 826.20,726.76 821.46,733.25"/>
    </edge>
    <edge id=":187_11" function="internal">
        <lane id=":187_11_0" index="0" speed="3.65" length="4.67" shape="819.82,710.62 820.42,711.94 820.33,712.83 819.57,713.29 818.13,713.34"/>
    </edge>
    <edge id=":187_12" function="internal">
        <lane id=":187_12_0" index="0" speed="9.10" length="21.57" shape="818.89,731.30 822.76,726.07 823.93,721.33 822.38,717.09 818.13,713.34"/>
    </edge>
    <edge id=":187_13" function="internal">
        <lane id=":187_13_0" index="0" speed="13.89" length="29.80" shape="818.89,731.30 822.44,726.41 827.00,718.82 831.18,711.02 833.61,705.47"/>
    </edge>
    <edge id=":187_14" function="internal">
        <lane id=":187_14_0" index="0" speed="8.83" length="2.88" shape="818.89,731.30 821.13,729.48"/>
    </edge>
    <edge id=":187_15" function="internal">
        <lane id=":187_15_0" index="0" speed="3.66" length="1.45" shape="818.89,731.30 820.27,730.82"/>
    </edge>
    <edge id=":187_18" function="internal">
        <lane id=":187_18_0" index="0" speed="8.83" length="22.37" shape="821.13,729.48 824.96,726.35 829.90,725.39 833.71,728.42 836.41,735.44"/>
    </edge>
    <edge id=":187_19" function="internal">
        <lane id=":187_19_0" index="0" speed="3.66" length="3.25" shape="820.27,730.82 821.15,730.99 821.55,731.80 821.46,733.25"/>
    </edge>
    <edge id=":192_0" function="internal">
        <lane id=":192_0_0" index="0" speed="8.96" length="17.37" shape="1139.84,239.26 1135.09,240.16 1131.70,242.28 1129.67,245.63 1129.01,250.20"/>
    </edge>
    <edge id=":192_1" function="internal">
        <lane id=":192_1_0" index="0" speed="13.89" length="23.92" shape="1139.84,239.26 1134.69,239.32 1127.87,239.12 1121.07,238.62 1116.01,237.82"/>
    </edge>
    <edge id=":192_2" function="internal">
        <lane id=":192_2_0" index="0" speed="3.65" length="1.44" shape="1139.84,239.26 1138.60,238.52"/>
    </edge>
    <edge id=":192_9" function="internal">
        <lane id=":192_9_0" index="0" speed="3.65" length="3.23" shape="1138.60,238.52 1138.16,237.74 1138.52,236.92 1139.67,236.06"/>
    </edge>
    <edge id=":192_3" function="internal">
        <lane id=":192_3_0" index="0" speed="13.89" length="23.21" shape="1116.55,234.65 1121.50,235.45 1128.05,235.93 1134.63,236.13 1139.67,236.06"/>
    </edge>
    <edge id=":192_4" function="internal">
        <lane id=":192_4_0" index="0" speed="10.87" length="3.25" shape="1116.55,234.65 1119.56,235.87"/>
    </edge>
    <edge id=":192_5" function="internal">
        <lane id=":192_5_0" index="0" speed="3.66" length="1.45" shape="1116.55,234.65 1117.60,235.64"/>
    </edge>
    <edge id=":192_10" function="internal">
        <lane id=":192_10_0" index="0" speed="10.87" length="18.39" shape="1119.56,235.87 1121.98,236.86 1125.87,240.19 1128.22,244.64 1129.01,250.20"/>
    </edge>
    <edge id=":192_11" function="internal">
        <lane id=":192_11_0" index="0" speed="3.66" length="3.25" shape="1117.60,235.64 1117.86,236.50 1117.33,237.22 1116.01,237.82"/>
    </edge>
    <edge id=":192_6" function="internal">
        <lane id=":192_6_0" index="0" speed="9.68" length="16.98" shape="1125.81,250.01 1125.18,245.65 1123.34,242.17 1120.29,239.55 1116.01,237.82"/>
    </edge>
    <edge id=":192_7" function="internal">
        <lane id=":192_7_0" index="0" speed="10.06" length="22.19" shape="1125.81,250.01 1126.66,244.18 1129.25,239.91 1133.59,237.21 1139.67,236.06"/>
    </edge>
    <edge id=":192_8" function="internal">
        <lane id=":192_8_0" index="0" speed="3.65" length="4.68" shape="1125.81,250.01 1126.68,248.86 1127.50,248.51 1128.28,248.95 1129.01,250.20"/>
    </edge>
    <edge id=":1947_0" function="internal">
        <lane id=":1947_0_0" index="0" speed="13.89" length="34.60" shape="156.00,405.23 152.14,399.63 146.53,390.78 141.03,381.84 137.52,376.00"/>
    </edge>
    <edge id=":1947_1" function="internal">
        <lane id=":1947_1_0" index="0" speed="13.89" length="9.99" shape="156.00,405.23 151.45,398.04 151.01,396.63"/>
    </edge>
    <edge id=":1947_2" function="internal">
        <lane id=":1947_2_0" index="0" speed="9.00" length="8.46" shape="156.00,405.23 151.81,398.46 151.77,397.97"/>
    </edge>
    <edge id=":1947_3" function="internal">
        <lane id=":1947_3_0" index="0" speed="3.65" length="1.44" shape="156.00,405.23 155.87,403.80"/>
    </edge>
    <edge id=":1947_16" function="internal">
        <lane id=":1947_16_0" index="0" speed="13.89" length="23.78" shape="151.01,396.63 149.02,390.32 148.71,382.09 150.50,373.34"/>
    </edge>
    <edge id=":1947_17" function="internal">
        <lane id=":1947_17_0" index="0" speed="9.00" length="17.29" shape="151.77,397.97 151.43,393.25 154.87,389.61 162.12,387.52"/>
    </edge>
    <edge id=":1947_18" function="internal">
        <lane id=":1947_18_0" index="0" speed="3.65" length="3.23" shape="155.87,403.80 156.24,402.98 157.11,402.79 158.49,403.22"/>
    </edge>
    <edge id=":1947_4" function="internal">
        <lane id=":1947_4_0" index="0" speed="7.67" length="18.28" shape="162.84,390.65 157.69,392.13 155.25,394.72 155.52,398.42 158.49,403.22"/>
    </edge>
    <edge id=":1947_5" function="internal">
        <lane id=":1947_5_0" index="0" speed="13.78" length="31.17" shape="162.84,390.65 155.44,390.56 148.76,388.09 142.79,383.24 137.52,376.00"/>
    </edge>
    <edge id=":1947_6" function="internal">
        <lane id=":1947_6_0" index="0" speed="9.40" length="26.86" shape="162.84,390.65 155.48,390.23 150.95,386.84 149.28,381.03 150.50,373.34"/>
    </edge>
    <edge id=":1947_7" function="internal">
        <lane id=":1947_7_0" index="0" speed="3.65" length="4.69" shape="162.84,390.65 161.49,390.14 160.91,389.44 161.13,388.57 162.12,387.52"/>
    </edge>
    <edge id=":1947_8" function="internal">
        <lane id=":1947_8_0" index="0" speed="8.35" length="20.88" shape="153.67,373.96 152.35,380.61 153.33,385.08 156.58,387.39 162.12,387.52"/>
    </edge>
    <edge id=":1947_9" function="internal">
        <lane id=":1947_9_0" index="0" speed="13.89" length="30.95" shape="153.67,373.96 151.98,382.06 152.22,389.64 154.39,396.69 158.49,403.22"/>
    </edge>
    <edge id=":1947_10" function="internal">
        <lane id=":1947_10_0" index="0" speed="7.86" length="21.36" shape="153.67,373.96 150.63,379.01 146.27,381.14 141.58,380.19 137.52,376.00"/>
    </edge>
    <edge id=":1947_11" function="internal">
        <lane id=":1947_11_0" index="0" speed="3.66" length="4.70" shape="153.67,373.96 152.64,374.99 151.78,375.23 151.06,374.68 150.50,373.34"/>
    </edge>
    <edge id=":1947_12" function="internal">
        <lane id=":1947_12_0" index="0" speed="6.86" length="15.87" shape="140.38,374.55 143.38,378.54 146.07,379.66 148.44,377.93 150.50,373.34"/>
    </edge>
    <edge id=":1947_13" function="internal">
        <lane id=":1947_13_0" index="0" speed="12.84" length="26.96" shape="140.38,374.55 144.98,380.92 150.13,385.21 155.85,387.41 162.12,387.52"/>
    </edge>
    <edge id=":1947_14" function="internal">
        <lane id=":1947_14_0" index="0" speed="13.89" length="33.92" shape="140.38,374.55 143.83,380.31 149.20,389.05 154.69,397.71 158.49,403.22"/>
    </edge>
    <edge id=":1947_15" function="internal">
        <lane id=":1947_15_0" index="0" speed="3.65" length="1.44" shape="140.38,374.55 140.21,375.98"/>
    </edge>
    <edge id=":1947_19" function="internal">
        <lane id=":1947_19_0" index="0" speed="3.65" length="3.24" shape="140.21,375.98 139.68,376.70 138.78,376.71 137.52,376.00"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="13.89" length="28.68" shape="1136.99,927.22 1131.22,926.09 1122.87,924.73 1114.50,923.53 1108.65,922.89"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" speed="13.89" length="2.68" shape="1136.99,927.22 1134.59,926.02"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" speed="3.65" length="1.33" shape="1136.99,927.22 1136.17,926.18"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" speed="13.89" length="26.53" shape="1134.59,926.02 1131.71,924.58 1124.62,919.59 1117.96,914.03 1113.92,909.66"/>
    </edge>
    <edge id=":2_10" function="internal">
        <lane id=":2_10_0" index="0" speed="3.65" length="3.36" shape="1136.17,926.18 1136.10,926.08 1135.97,925.19 1136.60,924.56 1138.00,924.17"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" speed="13.89" length="27.75" shape="1116.23,907.32 1120.06,911.58 1126.28,916.90 1132.92,921.64 1138.00,924.17"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" speed="8.68" length="24.83" shape="1116.23,907.32 1119.65,914.53 1119.53,919.53 1115.86,922.32 1108.65,922.89"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" speed="3.68" length="4.80" shape="1116.23,907.32 1116.53,908.77 1116.24,909.64 1115.37,909.94 1113.92,909.66"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" speed="7.10" length="16.14" shape="1108.84,919.70 1113.58,919.33 1116.00,917.54 1116.11,914.31 1113.92,909.66"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" speed="13.89" length="29.51" shape="1108.84,919.70 1114.82,920.36 1123.47,921.61 1132.09,923.02 1138.00,924.17"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" speed="3.65" length="1.44" shape="1108.84,919.70 1109.99,920.57"/>
    </edge>
    <edge id=":2_11" function="internal">
        <lane id=":2_11_0" index="0" speed="3.65" length="3.23" shape="1109.99,920.57 1110.34,921.39 1109.90,922.16 1108.65,922.89"/>
    </edge>
    <edge id=":2068_0" function="internal">
        <lane id=":2068_0_0" index="0" speed="9.37" length="20.46" shape="1010.77,1168.82 1005.53,1167.66 1001.15,1168.65 997.64,1171.79 995.01,1177.06"/>
    </edge>
    <edge id=":2068_1" function="internal">
        <lane id=":2068_1_0" index="0" speed="13.89" length="26.95" shape="1010.77,1168.82 1005.36,1167.39 997.61,1166.04 989.80,1165.08 984.19,1164.80"/>
    </edge>
    <edge id=":2068_2" function="internal">
        <lane id=":2068_2_0" index="0" speed="3.65" length="1.32" shape="1010.77,1168.82 1010.02,1167.74"/>
    </edge>
    <edge id=":2068_9" function="internal">
        <lane id=":2068_9_0" index="0" speed="3.65" length="3.35" shape="1010.02,1167.74 1009.95,1167.64 1009.87,1166.75 1010.53,1166.15 1011.94,1165.84"/>
    </edge>
    <edge id=":2068_3" function="internal">
        <lane id=":2068_3_0" index="0" speed="13.89" length="28.27" shape="984.05,1161.60 989.86,1161.91 998.12,1162.95 1006.32,1164.38 1011.94,1165.84"/>
    </edge>
    <edge id=":2068_4" function="internal">
        <lane id=":2068_4_0" index="0" speed="9.13" length="7.58" shape="984.05,1161.60 990.95,1162.29 991.48,1162.65"/>
    </edge>
    <edge id=":2068_5" function="internal">
        <lane id=":2068_5_0" index="0" speed="3.65" length="1.44" shape="984.05,1161.60 985.28,1162.35"/>
    </edge>
    <edge id=":2068_10" function="internal">
        <lane id=":2068_10_0" index="0" speed="9.13" length="16.63" shape="991.48,1162.65 995.08,1165.10 996.43,1170.02 995.01,1177.06"/>
    </edge>
    <edge id=":2068_11" function="internal">
        <lane id=":2068_11_0" index="0" speed="3.65" length="3.23" shape="985.28,1162.35 985.72,1163.13 985.35,1163.95 984.19,1164.80"/>
    </edge>
    <edge id=":2068_6" function="internal">
        <lane id=":2068_6_0" index="0" speed="7.80" length="17.32" shape="992.04,1175.85 993.06,1170.82 992.09,1167.30 989.13,1165.29 984.19,1164.80"/>
    </edge>
    <edge id=":2068_7" function="internal">
        <lane id=":2068_7_0" index="0" speed="10.43" length="25.62" shape="992.04,1175.85 995.32,1169.34 999.73,1165.51 1005.27,1164.34 1011.94,1165.84"/>
    </edge>
    <edge id=":2068_8" function="internal">
        <lane id=":2068_8_0" index="0" speed="3.65" length="4.68" shape="992.04,1175.85 993.24,1175.04 994.13,1174.97 994.72,1175.65 995.01,1177.06"/>
    </edge>
    <edge id=":2072_0" function="internal">
        <lane id=":2072_0_0" index="0" speed="3.65" length="4.67" shape="1378.63,69.72 1379.48,68.56 1380.30,68.19 1381.08,68.62 1381.83,69.86"/>
    </edge>
    <edge id=":210_0" function="internal">
        <lane id=":210_0_0" index="0" speed="13.89" length="41.01" shape="1102.49,430.93 1100.53,436.25 1095.30,442.95 1086.80,451.04 1075.03,460.51"/>
    </edge>
    <edge id=":210_1" function="internal">
        <lane id=":210_1_0" index="0" speed="13.87" length="15.31" shape="1102.49,430.93 1100.09,438.11 1094.35,443.30"/>
    </edge>
    <edge id=":210_2" function="internal">
        <lane id=":210_2_0" index="0" speed="3.66" length="4.19" shape="1102.49,430.93 1101.72,432.16 1100.92,432.58 1100.11,432.20 1099.56,431.43"/>
    </edge>
    <edge id=":210_9" function="internal">
        <lane id=":210_9_0" index="0" speed="13.87" length="24.37" shape="1094.35,443.30 1094.04,443.58 1084.32,447.34 1070.94,449.39"/>
    </edge>
    <edge id=":210_10" function="internal">
        <lane id=":210_10_0" index="0" speed="3.66" length="0.50" shape="1099.56,431.43 1099.27,431.02"/>
    </edge>
    <edge id=":210_3" function="internal">
        <lane id=":210_3_0" index="0" speed="13.09" length="35.23" shape="1070.35,446.22 1082.66,444.45 1091.59,441.32 1097.12,436.85 1099.27,431.02"/>
    </edge>
    <edge id=":210_4" function="internal">
        <lane id=":210_4_0" index="0" speed="7.27" length="20.34" shape="1070.35,446.22 1075.53,447.47 1078.31,451.23 1078.28,456.06 1075.03,460.51"/>
    </edge>
    <edge id=":210_5" function="internal">
        <lane id=":210_5_0" index="0" speed="3.66" length="4.70" shape="1070.35,446.22 1071.68,446.79 1072.23,447.51 1071.98,448.37 1070.94,449.39"/>
    </edge>
    <edge id=":210_6" function="internal">
        <lane id=":210_6_0" index="0" speed="6.77" length="17.37" shape="1073.72,457.48 1078.13,453.50 1079.14,450.82 1076.75,449.45 1070.94,449.39"/>
    </edge>
    <edge id=":210_7" function="internal">
        <lane id=":210_7_0" index="0" speed="13.89" length="37.30" shape="1073.72,457.48 1084.70,448.71 1092.62,441.38 1097.48,435.48 1099.27,431.02"/>
    </edge>
    <edge id=":210_8" function="internal">
        <lane id=":210_8_0" index="0" speed="3.69" length="1.29" shape="1073.72,457.48 1074.99,457.72"/>
    </edge>
    <edge id=":210_11" function="internal">
        <lane id=":210_11_0" index="0" speed="3.69" length="3.52" shape="1074.99,457.72 1075.18,457.75 1075.89,458.34 1075.84,459.26 1075.03,460.51"/>
    </edge>
    <edge id=":2181_0" function="internal">
        <lane id=":2181_0_0" index="0" speed="3.65" length="4.67" shape="-0.71,247.06 -1.43,245.81 -1.43,244.92 -0.72,244.38 0.71,244.20"/>
    </edge>
    <edge id=":2185_0" function="internal">
        <lane id=":2185_0_0" index="0" speed="3.65" length="4.67" shape="149.58,609.02 148.21,609.46 147.33,609.27 146.96,608.46 147.08,607.02"/>
    </edge>
    <edge id=":220_0" function="internal">
        <lane id=":220_0_0" index="0" speed="7.76" length="17.06" shape="943.69,386.14 940.54,382.49 937.26,381.28 933.84,382.52 930.30,386.20"/>
    </edge>
    <edge id=":220_1" function="internal">
        <lane id=":220_1_0" index="0" speed="13.89" length="27.15" shape="943.69,386.14 940.34,381.59 935.27,375.48 929.98,369.58 925.94,365.65"/>
    </edge>
    <edge id=":220_2" function="internal">
        <lane id=":220_2_0" index="0" speed="3.65" length="1.44" shape="943.69,386.14 943.73,384.69"/>
    </edge>
    <edge id=":220_9" function="internal">
        <lane id=":220_9_0" index="0" speed="3.65" length="3.23" shape="943.73,384.69 944.19,383.93 945.08,383.84 946.40,384.42"/>
    </edge>
    <edge id=":220_3" function="internal">
        <lane id=":220_3_0" index="0" speed="13.89" length="28.20" shape="927.94,363.15 932.09,367.21 937.63,373.38 942.93,379.76 946.40,384.42"/>
    </edge>
    <edge id=":220_4" function="internal">
        <lane id=":220_4_0" index="0" speed="10.87" length="7.70" shape="927.94,363.15 932.64,368.26 932.90,368.98"/>
    </edge>
    <edge id=":220_5" function="internal">
        <lane id=":220_5_0" index="0" speed="3.65" length="1.44" shape="927.94,363.15 928.38,364.53"/>
    </edge>
    <edge id=":220_10" function="internal">
        <lane id=":220_10_0" index="0" speed="10.87" length="18.47" shape="932.90,368.98 934.60,373.80 933.82,379.78 930.30,386.20"/>
    </edge>
    <edge id=":220_11" function="internal">
        <lane id=":220_11_0" index="0" speed="3.65" length="3.23" shape="928.38,364.53 928.19,365.40 927.37,365.78 925.94,365.65"/>
    </edge>
    <edge id=":220_6" function="internal">
        <lane id=":220_6_0" index="0" speed="9.88" length="21.45" shape="927.52,384.57 930.49,379.24 931.21,374.30 929.69,369.77 925.94,365.65"/>
    </edge>
    <edge id=":220_7" function="internal">
        <lane id=":220_7_0" index="0" speed="9.12" length="24.03" shape="927.52,384.57 932.53,379.37 937.34,377.62 941.96,379.30 946.40,384.42"/>
    </edge>
    <edge id=":220_8" function="internal">
        <lane id=":220_8_0" index="0" speed="3.66" length="4.70" shape="927.52,384.57 928.83,383.94 929.73,384.00 930.22,384.75 930.30,386.20"/>
    </edge>
    <edge id=":2231_0" function="internal">
        <lane id=":2231_0_0" index="0" speed="3.65" length="4.67" shape="198.81,297.91 200.23,297.69 201.07,298.01 201.31,298.86 200.97,300.27"/>
    </edge>
    <edge id=":2240_0" function="internal">
        <lane id=":2240_0_0" index="0" speed="3.65" length="4.67" shape="745.70,1285.63 745.19,1286.98 744.50,1287.55 743.63,1287.34 742.58,1286.35"/>
    </edge>
    <edge id=":2252_0" function="internal">
        <lane id=":2252_0_0" index="0" speed="3.65" length="4.67" shape="499.56,1313.30 498.15,1313.01 497.48,1312.42 497.55,1311.53 498.36,1310.34"/>
    </edge>
    <edge id=":2270_0" function="internal">
        <lane id=":2270_0_0" index="0" speed="3.65" length="4.67" shape="1217.58,1098.19 1218.94,1097.70 1219.82,1097.85 1220.23,1098.65 1220.16,1100.09"/>
    </edge>
    <edge id=":2276_0" function="internal">
        <lane id=":2276_0_0" index="0" speed="3.65" length="4.67" shape="987.20,1315.37 986.68,1316.71 985.98,1317.27 985.11,1317.05 984.08,1316.05"/>
    </edge>
    <edge id=":230_0" function="internal">
        <lane id=":230_0_0" index="0" speed="7.68" length="2.47" shape="710.31,509.45 710.31,508.72 710.38,508.22 710.55,507.74 710.89,507.09"/>
    </edge>
    <edge id=":230_1" function="internal">
        <lane id=":230_1_0" index="0" speed="13.89" length="0.82" shape="713.70,508.61 713.59,508.83 713.53,508.99 713.51,509.16 713.51,509.40"/>
    </edge>
    <edge id=":233_0" function="internal">
        <lane id=":233_0_0" index="0" speed="8.65" length="18.78" shape="736.71,765.67 734.96,760.60 732.11,757.56 728.15,756.56 723.09,757.59"/>
    </edge>
    <edge id=":233_1" function="internal">
        <lane id=":233_1_0" index="0" speed="9.16" length="24.43" shape="736.71,765.67 736.38,758.73 738.59,754.24 743.34,752.19 750.63,752.58"/>
    </edge>
    <edge id=":233_2" function="internal">
        <lane id=":233_2_0" index="0" speed="3.65" length="4.67" shape="736.71,765.67 737.26,764.34 737.97,763.79 738.83,764.03 739.85,765.06"/>
    </edge>
    <edge id=":233_3" function="internal">
        <lane id=":233_3_0" index="0" speed="7.81" length="17.40" shape="749.69,755.66 744.52,755.39 741.16,756.86 739.60,760.09 739.85,765.06"/>
    </edge>
    <edge id=":233_4" function="internal">
        <lane id=":233_4_0" index="0" speed="13.89" length="26.78" shape="749.69,755.66 744.12,755.33 736.31,755.63 728.54,756.44 723.09,757.59"/>
    </edge>
    <edge id=":233_5" function="internal">
        <lane id=":233_5_0" index="0" speed="3.66" length="1.23" shape="749.69,755.66 748.91,754.71"/>
    </edge>
    <edge id=":233_9" function="internal">
        <lane id=":233_9_0" index="0" speed="3.66" length="3.47" shape="748.91,754.71 748.77,754.54 748.62,753.65 749.24,753.00 750.63,752.58"/>
    </edge>
    <edge id=":233_6" function="internal">
        <lane id=":233_6_0" index="0" speed="13.89" length="29.19" shape="721.62,754.72 727.44,753.53 736.04,752.66 744.68,752.28 750.63,752.58"/>
    </edge>
    <edge id=":233_7" function="internal">
        <lane id=":233_7_0" index="0" speed="9.88" length="8.64" shape="721.62,754.72 728.43,753.30 730.07,753.68"/>
    </edge>
    <edge id=":233_8" function="internal">
        <lane id=":233_8_0" index="0" speed="3.66" length="1.45" shape="721.62,754.72 723.06,754.89"/>
    </edge>
    <edge id=":233_10" function="internal">
        <lane id=":233_10_0" index="0" speed="9.88" length="16.22" shape="730.07,753.68 733.74,754.55 737.54,758.47 739.85,765.06"/>
    </edge>
    <edge id=":233_11" function="internal">
        <lane id=":233_11_0" index="0" speed="3.66" length="3.26" shape="723.06,754.89 723.79,755.42 723.80,756.32 723.09,757.59"/>
    </edge>
    <edge id=":263_0" function="internal">
        <lane id=":263_0_0" index="0" speed="8.90" length="21.89" shape="1253.25,914.74 1247.99,913.07 1243.80,914.21 1240.67,918.13 1238.61,924.85"/>
    </edge>
    <edge id=":263_1" function="internal">
        <lane id=":263_1_0" index="0" speed="13.89" length="27.98" shape="1253.25,914.74 1247.41,912.71 1241.02,912.51 1234.06,914.14 1226.55,917.59"/>
    </edge>
    <edge id=":263_2" function="internal">
        <lane id=":263_2_0" index="0" speed="9.31" length="24.36" shape="1253.25,914.74 1247.56,910.61 1245.21,906.02 1246.20,900.96 1250.53,895.43"/>
    </edge>
    <edge id=":263_3" function="internal">
        <lane id=":263_3_0" index="0" speed="3.65" length="4.67" shape="1253.25,914.74 1252.56,913.47 1252.58,912.57 1253.31,912.05 1254.74,911.91"/>
    </edge>
    <edge id=":263_4" function="internal">
        <lane id=":263_4_0" index="0" speed="8.05" length="17.88" shape="1252.74,897.73 1249.57,901.79 1248.84,905.51 1250.57,908.88 1254.74,911.91"/>
    </edge>
    <edge id=":263_5" function="internal">
        <lane id=":263_5_0" index="0" speed="13.89" length="30.71" shape="1252.74,897.73 1249.15,902.74 1244.67,910.75 1240.70,919.02 1238.61,924.85"/>
    </edge>
    <edge id=":263_6" function="internal">
        <lane id=":263_6_0" index="0" speed="13.89" length="32.89" shape="1252.74,897.73 1247.75,901.95 1239.93,908.05 1231.98,913.95 1226.55,917.59"/>
    </edge>
    <edge id=":263_7" function="internal">
        <lane id=":263_7_0" index="0" speed="3.65" length="1.44" shape="1252.74,897.73 1251.33,897.99"/>
    </edge>
    <edge id=":263_16" function="internal">
        <lane id=":263_16_0" index="0" speed="3.65" length="3.23" shape="1251.33,897.99 1250.48,897.69 1250.22,896.84 1250.53,895.43"/>
    </edge>
    <edge id=":263_8" function="internal">
        <lane id=":263_8_0" index="0" speed="13.89" length="32.34" shape="1224.75,914.93 1230.11,911.34 1237.92,905.56 1245.59,899.59 1250.53,895.43"/>
    </edge>
    <edge id=":263_9" function="internal">
        <lane id=":263_9_0" index="0" speed="13.89" length="4.46" shape="1224.75,914.93 1228.81,913.08"/>
    </edge>
    <edge id=":263_10" function="internal">
        <lane id=":263_10_0" index="0" speed="8.09" length="2.48" shape="1224.75,914.93 1227.13,914.24"/>
    </edge>
    <edge id=":263_11" function="internal">
        <lane id=":263_11_0" index="0" speed="3.65" length="1.45" shape="1224.75,914.93 1226.20,914.92"/>
    </edge>
    <edge id=":263_17" function="internal">
        <lane id=":263_17_0" index="0" speed="13.89" length="26.96" shape="1228.81,913.08 1233.13,911.10 1240.92,909.32 1248.13,909.59 1254.74,911.91"/>
    </edge>
    <edge id=":263_18" function="internal">
        <lane id=":263_18_0" index="0" speed="8.09" length="19.79" shape="1227.13,914.24 1230.65,913.22 1235.44,914.67 1238.35,918.72 1238.61,924.85"/>
    </edge>
    <edge id=":263_19" function="internal">
        <lane id=":263_19_0" index="0" speed="3.65" length="3.24" shape="1226.20,914.92 1226.98,915.36 1227.10,916.25 1226.55,917.59"/>
    </edge>
    <edge id=":263_12" function="internal">
        <lane id=":263_12_0" index="0" speed="7.09" length="16.72" shape="1235.50,924.06 1235.85,918.84 1234.48,916.02 1231.38,915.61 1226.55,917.59"/>
    </edge>
    <edge id=":263_13" function="internal">
        <lane id=":263_13_0" index="0" speed="13.89" length="32.46" shape="1235.50,924.06 1237.73,918.00 1242.01,909.20 1246.79,900.67 1250.53,895.43"/>
    </edge>
    <edge id=":263_14" function="internal">
        <lane id=":263_14_0" index="0" speed="10.03" length="28.15" shape="1235.50,924.06 1237.93,916.09 1241.81,911.11 1247.35,909.57 1254.74,911.91"/>
    </edge>
    <edge id=":263_15" function="internal">
        <lane id=":263_15_0" index="0" speed="3.65" length="4.68" shape="1235.50,924.06 1236.57,923.09 1237.44,922.90 1238.12,923.48 1238.61,924.85"/>
    </edge>
    <edge id=":274_0" function="internal">
        <lane id=":274_0_0" index="0" speed="3.65" length="4.67" shape="1255.07,1062.15 1254.81,1063.57 1254.23,1064.25 1253.34,1064.20 1252.13,1063.41"/>
    </edge>
    <edge id=":294_0" function="internal">
        <lane id=":294_0_0" index="0" speed="6.49" length="4.21" shape="1434.71,910.55 1434.33,911.56 1433.77,912.42 1433.02,913.12 1432.09,913.67"/>
    </edge>
    <edge id=":294_1" function="internal">
        <lane id=":294_1_0" index="0" speed="4.12" length="1.40" shape="1430.75,910.77 1431.06,910.59 1431.31,910.35 1431.49,910.07 1431.62,909.73"/>
    </edge>
    <edge id=":326_0" function="internal">
        <lane id=":326_0_0" index="0" speed="6.97" length="3.24" shape="1274.18,697.49 1273.76,696.63 1273.56,695.99 1273.56,695.33 1273.70,694.39"/>
    </edge>
    <edge id=":326_1" function="internal">
        <lane id=":326_1_0" index="0" speed="4.37" length="1.08" shape="1276.85,694.96 1276.80,695.27 1276.80,695.49 1276.87,695.71 1277.01,695.99"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" speed="13.89" length="25.57" shape="998.12,871.96 995.08,876.40 991.45,882.82 988.05,889.40 985.73,894.29"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" speed="12.82" length="3.23" shape="998.12,871.96 995.73,874.14"/>
    </edge>
    <edge id=":4_2" function="internal">
        <lane id=":4_2_0" index="0" speed="3.66" length="1.45" shape="998.12,871.96 996.76,872.49"/>
    </edge>
    <edge id=":4_9" function="internal">
        <lane id=":4_9_0" index="0" speed="12.82" length="21.32" shape="995.73,874.14 993.32,876.36 988.04,879.03 982.28,879.97 976.04,879.18"/>
    </edge>
    <edge id=":4_10" function="internal">
        <lane id=":4_10_0" index="0" speed="3.66" length="3.25" shape="996.76,872.49 995.88,872.35 995.45,871.56 995.48,870.11"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" speed="11.80" length="20.70" shape="976.83,876.08 982.14,876.76 987.01,876.00 991.46,873.78 995.48,870.11"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" speed="9.71" length="24.08" shape="976.83,876.08 983.08,878.67 986.64,882.56 987.52,887.77 985.73,894.29"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" speed="3.65" length="4.67" shape="976.83,876.08 977.80,877.15 977.99,878.03 977.40,878.70 976.04,879.18"/>
    </edge>
    <edge id=":4_6" function="internal">
        <lane id=":4_6_0" index="0" speed="8.53" length="18.28" shape="982.80,893.00 984.16,888.06 983.49,884.10 980.78,881.15 976.04,879.18"/>
    </edge>
    <edge id=":4_7" function="internal">
        <lane id=":4_7_0" index="0" speed="13.89" length="26.21" shape="982.80,893.00 985.16,888.03 988.66,881.26 992.40,874.64 995.48,870.11"/>
    </edge>
    <edge id=":4_8" function="internal">
        <lane id=":4_8_0" index="0" speed="3.65" length="1.44" shape="982.80,893.00 984.01,892.23"/>
    </edge>
    <edge id=":4_11" function="internal">
        <lane id=":4_11_0" index="0" speed="3.65" length="3.23" shape="984.01,892.23 984.90,892.18 985.48,892.87 985.73,894.29"/>
    </edge>
    <edge id=":568_0" function="internal">
        <lane id=":568_0_0" index="0" speed="3.65" length="4.67" shape="940.96,1057.49 939.87,1058.44 939.00,1058.61 938.33,1058.02 937.88,1056.65"/>
    </edge>
    <edge id=":576_0" function="internal">
        <lane id=":576_0_0" index="0" speed="6.78" length="16.39" shape="824.19,210.27 822.09,205.34 819.81,203.59 817.35,205.02 814.72,209.64"/>
    </edge>
    <edge id=":576_1" function="internal">
        <lane id=":576_1_0" index="0" speed="13.89" length="47.09" shape="824.19,210.27 821.79,201.83 817.80,187.58 813.66,173.39 810.85,165.11"/>
    </edge>
    <edge id=":576_2" function="internal">
        <lane id=":576_2_0" index="0" speed="13.89" length="4.58" shape="824.19,210.27 823.65,205.72"/>
    </edge>
    <edge id=":576_3" function="internal">
        <lane id=":576_3_0" index="0" speed="3.65" length="1.44" shape="824.19,210.27 824.68,208.91"/>
    </edge>
    <edge id=":576_16" function="internal">
        <lane id=":576_16_0" index="0" speed="13.89" length="42.32" shape="823.65,205.72 823.16,201.63 822.39,186.92 822.05,172.18 822.31,163.45"/>
    </edge>
    <edge id=":576_17" function="internal">
        <lane id=":576_17_0" index="0" speed="3.65" length="3.24" shape="824.68,208.91 825.36,208.33 826.24,208.53 827.30,209.50"/>
    </edge>
    <edge id=":576_4" function="internal">
        <lane id=":576_4_0" index="0" speed="13.89" length="45.81" shape="825.50,163.78 825.23,172.33 825.54,186.70 826.28,201.04 827.30,209.50"/>
    </edge>
    <edge id=":576_5" function="internal">
        <lane id=":576_5_0" index="0" speed="13.89" length="47.13" shape="825.50,163.78 823.75,172.38 820.55,186.84 817.13,201.24 814.72,209.64"/>
    </edge>
    <edge id=":576_6" function="internal">
        <lane id=":576_6_0" index="0" speed="7.26" length="19.79" shape="825.50,163.78 823.15,168.42 819.03,170.22 814.48,169.13 810.85,165.11"/>
    </edge>
    <edge id=":576_7" function="internal">
        <lane id=":576_7_0" index="0" speed="3.65" length="4.68" shape="825.50,163.78 824.58,164.89 823.74,165.21 822.98,164.73 822.31,163.45"/>
    </edge>
    <edge id=":576_8" function="internal">
        <lane id=":576_8_0" index="0" speed="6.56" length="15.83" shape="814.00,164.26 816.81,168.85 819.13,170.25 820.96,168.45 822.31,163.45"/>
    </edge>
    <edge id=":576_9" function="internal">
        <lane id=":576_9_0" index="0" speed="13.89" length="47.16" shape="814.00,164.26 816.81,172.55 820.93,186.77 824.91,201.05 827.30,209.50"/>
    </edge>
    <edge id=":576_10" function="internal">
        <lane id=":576_10_0" index="0" speed="13.89" length="19.95" shape="814.00,164.26 818.14,175.40 819.20,183.40"/>
    </edge>
    <edge id=":576_11" function="internal">
        <lane id=":576_11_0" index="0" speed="3.67" length="1.47" shape="814.00,164.26 813.53,165.66"/>
    </edge>
    <edge id=":576_18" function="internal">
        <lane id=":576_18_0" index="0" speed="13.89" length="26.93" shape="819.20,183.40 819.64,186.67 818.50,198.09 814.72,209.64"/>
    </edge>
    <edge id=":576_19" function="internal">
        <lane id=":576_19_0" index="0" speed="3.67" length="3.29" shape="813.53,165.66 812.85,166.26 811.96,166.08 810.85,165.11"/>
    </edge>
    <edge id=":576_12" function="internal">
        <lane id=":576_12_0" index="0" speed="13.89" length="44.89" shape="811.69,208.56 815.28,197.56 816.33,186.66 814.86,175.84 810.85,165.11"/>
    </edge>
    <edge id=":576_13" function="internal">
        <lane id=":576_13_0" index="0" speed="13.89" length="46.36" shape="811.69,208.56 814.08,200.28 817.45,186.14 820.59,171.94 822.31,163.45"/>
    </edge>
    <edge id=":576_14" function="internal">
        <lane id=":576_14_0" index="0" speed="7.57" length="20.83" shape="811.69,208.56 815.24,204.19 819.85,202.94 824.27,204.74 827.30,209.50"/>
    </edge>
    <edge id=":576_15" function="internal">
        <lane id=":576_15_0" index="0" speed="3.65" length="4.69" shape="811.69,208.56 812.85,207.70 813.74,207.59 814.36,208.24 814.72,209.64"/>
    </edge>
    <edge id=":579_0" function="internal">
        <lane id=":579_0_0" index="0" speed="13.89" length="52.73" shape="697.79,1005.91 696.29,988.34 692.99,974.47 687.89,964.29 681.00,957.82"/>
    </edge>
    <edge id=":579_1" function="internal">
        <lane id=":579_1_0" index="0" speed="13.89" length="54.67" shape="697.79,1005.91 697.51,995.86 697.25,978.32 697.54,960.93 698.91,951.35"/>
    </edge>
    <edge id=":579_2" function="internal">
        <lane id=":579_2_0" index="0" speed="7.06" length="19.57" shape="697.79,1005.91 699.27,1000.98 703.07,998.42 707.70,998.65 711.64,1002.05"/>
    </edge>
    <edge id=":579_3" function="internal">
        <lane id=":579_3_0" index="0" speed="3.67" length="4.74" shape="697.79,1005.91 698.34,1004.55 699.05,1003.99 699.93,1004.22 700.97,1005.25"/>
    </edge>
    <edge id=":579_4" function="internal">
        <lane id=":579_4_0" index="0" speed="6.68" length="17.30" shape="708.49,1003.03 705.02,998.20 702.61,996.97 701.26,999.31 700.97,1005.25"/>
    </edge>
    <edge id=":579_5" function="internal">
        <lane id=":579_5_0" index="0" speed="13.89" length="52.98" shape="708.49,1003.03 703.71,994.52 695.39,979.78 686.74,965.36 681.00,957.82"/>
    </edge>
    <edge id=":579_6" function="internal">
        <lane id=":579_6_0" index="0" speed="13.89" length="9.38" shape="708.49,1003.03 705.32,994.20"/>
    </edge>
    <edge id=":579_7" function="internal">
        <lane id=":579_7_0" index="0" speed="3.69" length="1.35" shape="708.49,1003.03 708.87,1001.74"/>
    </edge>
    <edge id=":579_16" function="internal">
        <lane id=":579_16_0" index="0" speed="13.89" length="43.58" shape="705.32,994.20 704.65,992.35 700.90,975.96 698.54,960.18 698.91,951.35"/>
    </edge>
    <edge id=":579_17" function="internal">
        <lane id=":579_17_0" index="0" speed="3.69" length="3.47" shape="708.87,1001.74 708.91,1001.60 709.58,1000.96 710.49,1001.11 711.64,1002.05"/>
    </edge>
    <edge id=":579_8" function="internal">
        <lane id=":579_8_0" index="0" speed="13.89" length="52.26" shape="701.57,953.11 698.37,961.95 698.98,973.05 703.41,986.42 711.64,1002.05"/>
    </edge>
    <edge id=":579_9" function="internal">
        <lane id=":579_9_0" index="0" speed="13.89" length="52.23" shape="701.57,953.11 700.29,962.32 700.18,978.87 700.61,995.58 700.97,1005.25"/>
    </edge>
    <edge id=":579_10" function="internal">
        <lane id=":579_10_0" index="0" speed="10.41" length="23.81" shape="701.57,953.11 697.27,957.96 692.40,960.36 686.98,960.32 681.00,957.82"/>
    </edge>
    <edge id=":579_11" function="internal">
        <lane id=":579_11_0" index="0" speed="3.65" length="4.67" shape="701.57,953.11 700.24,953.67 699.35,953.56 698.91,952.79 698.91,951.35"/>
    </edge>
    <edge id=":579_12" function="internal">
        <lane id=":579_12_0" index="0" speed="9.31" length="18.84" shape="682.63,955.07 687.36,957.04 691.65,957.08 695.50,955.18 698.91,951.35"/>
    </edge>
    <edge id=":579_13" function="internal">
        <lane id=":579_13_0" index="0" speed="13.89" length="55.28" shape="682.63,955.07 688.61,962.89 697.78,977.91 706.62,993.26 711.64,1002.05"/>
    </edge>
    <edge id=":579_14" function="internal">
        <lane id=":579_14_0" index="0" speed="13.89" length="10.46" shape="682.63,955.07 687.25,962.73 687.82,964.13"/>
    </edge>
    <edge id=":579_15" function="internal">
        <lane id=":579_15_0" index="0" speed="3.65" length="4.13" shape="682.63,955.07 683.25,956.37 683.19,957.26 682.44,957.75 681.54,957.79"/>
    </edge>
    <edge id=":579_18" function="internal">
        <lane id=":579_18_0" index="0" speed="13.89" length="43.26" shape="687.82,964.13 693.30,977.78 698.59,994.01 700.97,1005.25"/>
    </edge>
    <edge id=":579_19" function="internal">
        <lane id=":579_19_0" index="0" speed="3.65" length="0.55" shape="681.54,957.79 681.00,957.82"/>
    </edge>
    <edge id=":598_0" function="internal">
        <lane id=":598_0_0" index="0" speed="9.98" length="17.16" shape="839.34,1070.97 837.02,1066.99 833.99,1064.26 830.26,1062.78 825.81,1062.57"/>
    </edge>
    <edge id=":598_1" function="internal">
        <lane id=":598_1_0" index="0" speed="10.29" length="21.13" shape="839.34,1070.97 837.85,1065.50 838.30,1060.63 840.69,1056.36 845.01,1052.69"/>
    </edge>
    <edge id=":598_2" function="internal">
        <lane id=":598_2_0" index="0" speed="3.65" length="4.67" shape="839.34,1070.97 839.60,1069.56 840.18,1068.88 841.08,1068.93 842.28,1069.72"/>
    </edge>
    <edge id=":598_3" function="internal">
        <lane id=":598_3_0" index="0" speed="9.16" length="16.56" shape="846.73,1055.39 843.34,1058.27 841.47,1061.62 841.12,1065.43 842.28,1069.72"/>
    </edge>
    <edge id=":598_4" function="internal">
        <lane id=":598_4_0" index="0" speed="13.89" length="22.22" shape="846.73,1055.39 842.38,1057.59 836.56,1059.83 830.59,1061.64 825.81,1062.57"/>
    </edge>
    <edge id=":598_5" function="internal">
        <lane id=":598_5_0" index="0" speed="3.65" length="1.44" shape="846.73,1055.39 845.29,1055.36"/>
    </edge>
    <edge id=":598_9" function="internal">
        <lane id=":598_9_0" index="0" speed="3.65" length="3.23" shape="845.29,1055.36 844.52,1054.90 844.43,1054.01 845.01,1052.69"/>
    </edge>
    <edge id=":598_6" function="internal">
        <lane id=":598_6_0" index="0" speed="13.89" length="20.70" shape="825.54,1059.38 830.09,1058.53 835.56,1056.88 840.89,1054.81 845.01,1052.69"/>
    </edge>
    <edge id=":598_7" function="internal">
        <lane id=":598_7_0" index="0" speed="11.04" length="2.99" shape="825.54,1059.38 828.53,1059.52"/>
    </edge>
    <edge id=":598_8" function="internal">
        <lane id=":598_8_0" index="0" speed="3.65" length="1.33" shape="825.54,1059.38 826.70,1060.02"/>
    </edge>
    <edge id=":598_10" function="internal">
        <lane id=":598_10_0" index="0" speed="11.04" length="18.21" shape="828.53,1059.52 831.05,1059.64 835.68,1061.45 839.42,1064.81 842.28,1069.72"/>
    </edge>
    <edge id=":598_11" function="internal">
        <lane id=":598_11_0" index="0" speed="3.65" length="3.34" shape="826.70,1060.02 826.80,1060.07 827.27,1060.83 826.94,1061.67 825.81,1062.57"/>
    </edge>
    <edge id=":609_0" function="internal">
        <lane id=":609_0_0" index="0" speed="13.89" length="23.49" shape="734.66,292.23 730.40,294.93 725.24,299.17 720.41,303.80 717.11,307.66"/>
    </edge>
    <edge id=":609_1" function="internal">
        <lane id=":609_1_0" index="0" speed="13.89" length="2.63" shape="734.66,292.23 732.15,293.01"/>
    </edge>
    <edge id=":609_2" function="internal">
        <lane id=":609_2_0" index="0" speed="3.65" length="1.30" shape="734.66,292.23 733.38,292.01"/>
    </edge>
    <edge id=":609_9" function="internal">
        <lane id=":609_9_0" index="0" speed="13.89" length="22.24" shape="732.15,293.01 729.21,293.93 723.37,294.27 717.15,293.26 710.56,290.89"/>
    </edge>
    <edge id=":609_10" function="internal">
        <lane id=":609_10_0" index="0" speed="3.65" length="3.37" shape="733.38,292.01 733.24,291.99 732.55,291.43 732.58,290.53 733.34,289.31"/>
    </edge>
    <edge id=":609_3" function="internal">
        <lane id=":609_3_0" index="0" speed="13.89" length="21.98" shape="712.05,288.05 717.91,290.17 723.41,291.08 728.56,290.79 733.34,289.31"/>
    </edge>
    <edge id=":609_4" function="internal">
        <lane id=":609_4_0" index="0" speed="9.68" length="24.16" shape="712.05,288.05 717.66,291.66 720.38,296.13 720.20,301.46 717.11,307.66"/>
    </edge>
    <edge id=":609_5" function="internal">
        <lane id=":609_5_0" index="0" speed="3.65" length="4.68" shape="712.05,288.05 712.74,289.32 712.72,290.22 711.99,290.74 710.56,290.89"/>
    </edge>
    <edge id=":609_6" function="internal">
        <lane id=":609_6_0" index="0" speed="8.52" length="18.45" shape="714.47,305.85 716.82,301.13 716.95,297.06 714.86,293.65 710.56,290.89"/>
    </edge>
    <edge id=":609_7" function="internal">
        <lane id=":609_7_0" index="0" speed="13.89" length="25.21" shape="714.47,305.85 717.97,301.82 723.26,296.81 728.87,292.18 733.34,289.31"/>
    </edge>
    <edge id=":609_8" function="internal">
        <lane id=":609_8_0" index="0" speed="3.65" length="1.44" shape="714.47,305.85 715.81,305.31"/>
    </edge>
    <edge id=":609_11" function="internal">
        <lane id=":609_11_0" index="0" speed="3.65" length="3.23" shape="715.81,305.31 716.70,305.43 717.13,306.22 717.11,307.66"/>
    </edge>
    <edge id=":611_0" function="internal">
        <lane id=":611_0_0" index="0" speed="3.65" length="4.67" shape="912.35,-1.16 913.77,-1.41 914.62,-1.11 914.88,-0.25 914.57,1.16"/>
    </edge>
    <edge id=":653_0" function="internal">
        <lane id=":653_0_0" index="0" speed="4.40" length="1.05" shape="718.73,92.99 718.42,92.93 718.21,92.92 718.00,92.97 717.72,93.09"/>
    </edge>
    <edge id=":653_1" function="internal">
        <lane id=":653_1_0" index="0" speed="7.02" length="3.15" shape="716.39,90.18 717.24,89.81 717.87,89.66 718.52,89.68 719.43,89.86"/>
    </edge>
    <edge id=":766_0" function="internal">
        <lane id=":766_0_0" index="0" speed="10.29" length="23.49" shape="647.73,1180.22 641.55,1179.10 636.40,1180.26 632.25,1183.72 629.13,1189.46"/>
    </edge>
    <edge id=":766_1" function="internal">
        <lane id=":766_1_0" index="0" speed="13.89" length="29.79" shape="647.73,1180.22 641.81,1179.04 633.03,1178.04 624.20,1177.38 618.14,1177.22"/>
    </edge>
    <edge id=":766_2" function="internal">
        <lane id=":766_2_0" index="0" speed="8.96" length="2.88" shape="647.73,1180.22 645.15,1178.95"/>
    </edge>
    <edge id=":766_3" function="internal">
        <lane id=":766_3_0" index="0" speed="3.66" length="1.45" shape="647.73,1180.22 646.73,1179.16"/>
    </edge>
    <edge id=":766_16" function="internal">
        <lane id=":766_16_0" index="0" speed="8.96" length="21.15" shape="645.15,1178.95 641.17,1177.00 638.11,1172.99 638.55,1168.18 642.49,1162.58"/>
    </edge>
    <edge id=":766_17" function="internal">
        <lane id=":766_17_0" index="0" speed="3.66" length="3.25" shape="646.73,1179.16 646.52,1178.29 647.09,1177.59 648.44,1177.08"/>
    </edge>
    <edge id=":766_4" function="internal">
        <lane id=":766_4_0" index="0" speed="7.57" length="16.75" shape="644.82,1164.78 642.06,1168.69 641.75,1172.05 643.88,1174.84 648.44,1177.08"/>
    </edge>
    <edge id=":766_5" function="internal">
        <lane id=":766_5_0" index="0" speed="13.89" length="29.30" shape="644.82,1164.78 641.16,1169.51 636.35,1176.73 631.85,1184.14 629.13,1189.46"/>
    </edge>
    <edge id=":766_6" function="internal">
        <lane id=":766_6_0" index="0" speed="13.89" length="29.64" shape="644.82,1164.78 639.90,1168.23 632.06,1172.29 623.93,1175.70 618.14,1177.22"/>
    </edge>
    <edge id=":766_7" function="internal">
        <lane id=":766_7_0" index="0" speed="3.65" length="4.67" shape="644.82,1164.78 643.41,1165.10 642.55,1164.84 642.25,1164.00 642.49,1162.58"/>
    </edge>
    <edge id=":766_8" function="internal">
        <lane id=":766_8_0" index="0" speed="13.89" length="27.25" shape="618.00,1174.03 623.45,1172.66 630.83,1169.59 637.92,1165.87 642.49,1162.58"/>
    </edge>
    <edge id=":766_9" function="internal">
        <lane id=":766_9_0" index="0" speed="13.89" length="30.64" shape="618.00,1174.03 624.20,1174.19 633.32,1174.87 642.39,1175.90 648.44,1177.08"/>
    </edge>
    <edge id=":766_10" function="internal">
        <lane id=":766_10_0" index="0" speed="9.13" length="7.44" shape="618.00,1174.03 625.17,1174.72 625.37,1174.86"/>
    </edge>
    <edge id=":766_11" function="internal">
        <lane id=":766_11_0" index="0" speed="3.65" length="1.44" shape="618.00,1174.03 619.24,1174.78"/>
    </edge>
    <edge id=":766_18" function="internal">
        <lane id=":766_18_0" index="0" speed="9.13" length="17.14" shape="625.37,1174.86 629.42,1177.53 630.74,1182.44 629.13,1189.46"/>
    </edge>
    <edge id=":766_19" function="internal">
        <lane id=":766_19_0" index="0" speed="3.65" length="3.23" shape="619.24,1174.78 619.67,1175.56 619.30,1176.38 618.14,1177.22"/>
    </edge>
    <edge id=":766_12" function="internal">
        <lane id=":766_12_0" index="0" speed="7.82" length="17.68" shape="626.14,1188.32 627.29,1183.27 626.35,1179.74 623.29,1177.72 618.14,1177.22"/>
    </edge>
    <edge id=":766_13" function="internal">
        <lane id=":766_13_0" index="0" speed="13.89" length="30.55" shape="626.14,1188.32 628.96,1182.84 633.69,1175.06 638.74,1167.48 642.49,1162.58"/>
    </edge>
    <edge id=":766_14" function="internal">
        <lane id=":766_14_0" index="0" speed="11.25" length="28.25" shape="626.14,1188.32 629.91,1181.38 634.88,1177.19 641.06,1175.75 648.44,1177.08"/>
    </edge>
    <edge id=":766_15" function="internal">
        <lane id=":766_15_0" index="0" speed="3.65" length="4.67" shape="626.14,1188.32 627.31,1187.49 628.20,1187.40 628.81,1188.06 629.13,1189.46"/>
    </edge>
    <edge id=":778_0" function="internal">
        <lane id=":778_0_0" index="0" speed="13.89" length="25.07" shape="494.37,960.50 492.38,955.33 488.87,950.75 483.86,946.76 477.34,943.37"/>
    </edge>
    <edge id=":778_1" function="internal">
        <lane id=":778_1_0" index="0" speed="13.89" length="28.20" shape="494.37,960.50 493.23,954.80 491.80,946.62 490.55,938.43 489.97,932.66"/>
    </edge>
    <edge id=":778_2" function="internal">
        <lane id=":778_2_0" index="0" speed="11.09" length="6.24" shape="494.37,960.50 493.83,954.28"/>
    </edge>
    <edge id=":778_3" function="internal">
        <lane id=":778_3_0" index="0" speed="3.66" length="1.45" shape="494.37,960.50 494.72,959.09"/>
    </edge>
    <edge id=":778_16" function="internal">
        <lane id=":778_16_0" index="0" speed="11.09" length="18.54" shape="493.83,954.28 493.79,953.84 495.32,948.29 498.95,943.88 504.70,940.58"/>
    </edge>
    <edge id=":778_17" function="internal">
        <lane id=":778_17_0" index="0" speed="3.66" length="3.26" shape="494.72,959.09 495.34,958.43 496.23,958.54 497.40,959.40"/>
    </edge>
    <edge id=":778_4" function="internal">
        <lane id=":778_4_0" index="0" speed="9.97" length="19.86" shape="505.89,943.55 501.21,946.21 498.23,949.74 496.97,954.13 497.40,959.40"/>
    </edge>
    <edge id=":778_5" function="internal">
        <lane id=":778_5_0" index="0" speed="13.89" length="28.77" shape="505.89,943.55 500.12,944.58 491.60,944.89 483.09,944.48 477.34,943.37"/>
    </edge>
    <edge id=":778_6" function="internal">
        <lane id=":778_6_0" index="0" speed="9.22" length="24.48" shape="505.89,943.55 499.07,945.21 494.14,943.95 491.11,939.77 489.97,932.66"/>
    </edge>
    <edge id=":778_7" function="internal">
        <lane id=":778_7_0" index="0" speed="3.65" length="4.67" shape="505.89,943.55 504.48,943.26 503.81,942.66 503.88,941.77 504.70,940.58"/>
    </edge>
    <edge id=":778_8" function="internal">
        <lane id=":778_8_0" index="0" speed="7.91" length="17.66" shape="493.18,932.77 494.00,937.88 496.19,940.89 499.76,941.79 504.70,940.58"/>
    </edge>
    <edge id=":778_9" function="internal">
        <lane id=":778_9_0" index="0" speed="13.89" length="26.97" shape="493.18,932.77 493.73,938.36 494.92,946.13 496.29,953.88 497.40,959.40"/>
    </edge>
    <edge id=":778_10" function="internal">
        <lane id=":778_10_0" index="0" speed="9.12" length="3.24" shape="493.18,932.77 492.80,935.99"/>
    </edge>
    <edge id=":778_11" function="internal">
        <lane id=":778_11_0" index="0" speed="3.65" length="1.31" shape="493.18,932.77 492.41,933.84"/>
    </edge>
    <edge id=":778_18" function="internal">
        <lane id=":778_18_0" index="0" speed="9.12" length="21.57" shape="492.80,935.99 492.33,939.99 489.41,944.17 484.41,945.29 477.34,943.37"/>
    </edge>
    <edge id=":778_19" function="internal">
        <lane id=":778_19_0" index="0" speed="3.65" length="3.37" shape="492.41,933.84 492.33,933.94 491.52,934.32 490.73,933.89 489.97,932.66"/>
    </edge>
    <edge id=":778_12" function="internal">
        <lane id=":778_12_0" index="0" speed="7.83" length="17.95" shape="478.59,940.42 483.67,941.80 487.27,940.96 489.37,937.91 489.97,932.66"/>
    </edge>
    <edge id=":778_13" function="internal">
        <lane id=":778_13_0" index="0" speed="13.89" length="26.34" shape="478.59,940.42 483.96,941.54 491.63,941.94 499.31,941.62 504.70,940.58"/>
    </edge>
    <edge id=":778_14" function="internal">
        <lane id=":778_14_0" index="0" speed="13.89" length="27.73" shape="478.59,940.42 485.79,944.17 491.32,948.58 495.20,953.66 497.40,959.40"/>
    </edge>
    <edge id=":778_15" function="internal">
        <lane id=":778_15_0" index="0" speed="3.65" length="4.67" shape="478.59,940.42 479.38,941.63 479.44,942.52 478.75,943.10 477.34,943.37"/>
    </edge>
    <edge id=":793_0" function="internal">
        <lane id=":793_0_0" index="0" speed="13.89" length="35.97" shape="677.90,440.63 677.43,447.68 676.12,458.65 674.29,469.45 672.23,476.03"/>
    </edge>
    <edge id=":793_1" function="internal">
        <lane id=":793_1_0" index="0" speed="7.65" length="3.30" shape="677.90,440.63 677.02,443.81"/>
    </edge>
    <edge id=":793_2" function="internal">
        <lane id=":793_2_0" index="0" speed="3.65" length="1.44" shape="677.90,440.63 677.19,441.88"/>
    </edge>
    <edge id=":793_9" function="internal">
        <lane id=":793_9_0" index="0" speed="7.65" length="17.76" shape="677.02,443.81 676.41,445.97 672.60,448.66 667.64,448.48 662.72,445.24"/>
    </edge>
    <edge id=":793_10" function="internal">
        <lane id=":793_10_0" index="0" speed="3.65" length="3.24" shape="677.19,441.88 676.42,442.34 675.59,442.00 674.70,440.85"/>
    </edge>
    <edge id=":793_3" function="internal">
        <lane id=":793_3_0" index="0" speed="6.72" length="15.87" shape="665.71,443.75 669.69,447.24 672.52,447.92 674.19,445.79 674.70,440.85"/>
    </edge>
    <edge id=":793_4" function="internal">
        <lane id=":793_4_0" index="0" speed="13.69" length="35.79" shape="665.71,443.75 672.24,452.34 675.51,460.58 675.50,468.48 672.23,476.03"/>
    </edge>
    <edge id=":793_5" function="internal">
        <lane id=":793_5_0" index="0" speed="3.70" length="4.87" shape="665.71,443.75 665.52,445.24 664.96,445.99 664.03,445.99 662.72,445.24"/>
    </edge>
    <edge id=":793_6" function="internal">
        <lane id=":793_6_0" index="0" speed="13.03" length="32.32" shape="669.56,474.26 672.29,467.70 672.06,460.68 668.87,453.19 662.72,445.24"/>
    </edge>
    <edge id=":793_7" function="internal">
        <lane id=":793_7_0" index="0" speed="13.89" length="33.92" shape="669.56,474.26 671.54,467.99 673.19,457.87 674.31,447.60 674.70,440.85"/>
    </edge>
    <edge id=":793_8" function="internal">
        <lane id=":793_8_0" index="0" speed="3.65" length="1.17" shape="669.56,474.26 670.64,473.81"/>
    </edge>
    <edge id=":793_11" function="internal">
        <lane id=":793_11_0" index="0" speed="3.65" length="3.51" shape="670.64,473.81 670.89,473.71 671.78,473.82 672.23,474.59 672.23,476.03"/>
    </edge>
    <edge id=":804_0" function="internal">
        <lane id=":804_0_0" index="0" speed="13.89" length="19.18" shape="470.67,869.31 467.90,865.92 463.94,862.53 459.56,859.72 455.52,858.02"/>
    </edge>
    <edge id=":804_1" function="internal">
        <lane id=":804_1_0" index="0" speed="10.32" length="2.56" shape="470.67,869.31 469.63,866.97"/>
    </edge>
    <edge id=":804_2" function="internal">
        <lane id=":804_2_0" index="0" speed="3.65" length="1.34" shape="470.67,869.31 470.65,867.97"/>
    </edge>
    <edge id=":804_9" function="internal">
        <lane id=":804_9_0" index="0" speed="10.32" length="18.64" shape="469.63,866.97 468.24,863.85 467.79,858.84 469.32,854.29 472.83,850.20"/>
    </edge>
    <edge id=":804_10" function="internal">
        <lane id=":804_10_0" index="0" speed="3.65" length="3.34" shape="470.65,867.97 470.65,867.87 471.09,867.08 471.98,866.96 473.32,867.50"/>
    </edge>
    <edge id=":804_3" function="internal">
        <lane id=":804_3_0" index="0" speed="9.20" length="16.63" shape="475.05,852.51 472.28,855.73 471.07,859.30 471.42,863.22 473.32,867.50"/>
    </edge>
    <edge id=":804_4" function="internal">
        <lane id=":804_4_0" index="0" speed="13.03" length="21.12" shape="475.05,852.51 470.27,855.91 465.42,857.96 460.51,858.66 455.52,858.02"/>
    </edge>
    <edge id=":804_5" function="internal">
        <lane id=":804_5_0" index="0" speed="3.65" length="4.68" shape="475.05,852.51 473.63,852.77 472.78,852.47 472.52,851.61 472.83,850.20"/>
    </edge>
    <edge id=":804_6" function="internal">
        <lane id=":804_6_0" index="0" speed="12.01" length="17.87" shape="456.33,854.93 460.52,855.46 464.67,854.85 468.77,853.09 472.83,850.20"/>
    </edge>
    <edge id=":804_7" function="internal">
        <lane id=":804_7_0" index="0" speed="13.89" length="21.40" shape="456.33,854.93 460.66,856.82 465.67,860.08 470.26,863.91 473.32,867.50"/>
    </edge>
    <edge id=":804_8" function="internal">
        <lane id=":804_8_0" index="0" speed="3.65" length="1.44" shape="456.33,854.93 457.29,856.00"/>
    </edge>
    <edge id=":804_11" function="internal">
        <lane id=":804_11_0" index="0" speed="3.65" length="3.23" shape="457.29,856.00 457.47,856.88 456.88,857.55 455.52,858.02"/>
    </edge>
    <edge id=":812_0" function="internal">
        <lane id=":812_0_0" index="0" speed="6.07" length="7.99" shape="445.30,1082.14 444.36,1080.14 444.31,1078.35 445.14,1076.76 446.86,1075.37"/>
    </edge>
    <edge id=":812_1" function="internal">
        <lane id=":812_1_0" index="0" speed="3.90" length="2.66" shape="448.49,1078.13 447.92,1078.59 447.65,1079.12 447.66,1079.71 447.97,1080.38"/>
    </edge>
    <edge id=":844_0" function="internal">
        <lane id=":844_0_0" index="0" speed="13.89" length="0.21" shape="264.80,939.60 264.61,939.67"/>
    </edge>
    <edge id=":844_1" function="internal">
        <lane id=":844_1_0" index="0" speed="13.89" length="0.30" shape="263.51,936.66 263.80,936.56"/>
    </edge>
    <edge id=":863_0" function="internal">
        <lane id=":863_0_0" index="0" speed="3.95" length="2.00" shape="606.33,419.54 605.80,419.59 605.37,419.78 605.03,420.11 604.78,420.58"/>
    </edge>
    <edge id=":863_1" function="internal">
        <lane id=":863_1_0" index="0" speed="6.17" length="6.01" shape="601.78,419.45 602.53,418.05 603.55,417.07 604.85,416.50 606.43,416.35"/>
    </edge>
    <edge id=":889_0" function="internal">
        <lane id=":889_0_0" index="0" speed="6.57" length="15.08" shape="538.08,591.32 533.68,589.23 532.17,587.04 533.54,584.75 537.79,582.38"/>
    </edge>
    <edge id=":889_1" function="internal">
        <lane id=":889_1_0" index="0" speed="4.16" length="5.03" shape="539.05,585.32 537.63,586.11 537.17,586.87 537.68,587.60 539.14,588.30"/>
    </edge>

    <edge id="-1006" from="1005" to="233" priority="-1" shape="645.94,731.82 651.24,738.26 657.30,744.00 664.01,748.95 671.28,753.04 679.00,756.20 687.05,758.39 695.31,759.57 703.65,759.73 711.94,758.87 720.07,756.99 727.91,754.13 735.33,750.32">
        <lane id="-1006_0" index="0" speed="13.89" length="66.24" shape="659.17,743.39 664.88,747.60 671.98,751.60 679.52,754.68 687.37,756.82 695.44,757.97 703.58,758.13 711.68,757.29 719.61,755.45 721.62,754.72"/>
    </edge>
    <edge id="-1119" from="1005" to="889" priority="-1" shape="645.94,731.82 644.13,715.51 640.67,699.46 635.59,683.86 628.95,668.85 620.81,654.60 611.27,641.25 600.41,628.94 588.35,617.81 575.22,607.96 561.16,599.50 546.31,592.51 530.82,587.08">
        <lane id="-1119_0" index="0" speed="13.89" length="175.94" shape="643.14,721.11 642.55,715.77 639.12,699.88 634.09,684.43 627.52,669.57 619.46,655.46 610.02,642.25 599.26,630.06 587.32,619.04 574.33,609.29 560.40,600.91 545.70,593.99 538.08,591.32"/>
    </edge>
    <edge id="-1132" from="1131" to="1005" priority="-1" shape="577.60,804.68 586.45,802.99 595.05,800.30 603.29,796.65 611.05,792.08 618.25,786.66 624.78,780.45 630.56,773.54 635.51,766.01 639.57,757.97 642.69,749.51 644.82,740.76 645.94,731.82">
        <lane id="-1132_0" index="0" speed="13.89" length="77.46" shape="588.25,800.75 594.49,798.80 602.56,795.22 610.16,790.75 617.21,785.44 623.61,779.35 629.27,772.58 634.12,765.21 638.10,757.33 641.16,749.04 641.23,748.74"/>
    </edge>
    <edge id="-122" from="121" to="16" priority="-1" shape="1328.13,478.77 1322.39,494.64 1315.39,510.00 1307.16,524.74 1297.78,538.77 1287.28,551.99 1275.76,564.32 1263.27,575.68 1249.91,585.99 1235.75,595.19 1220.90,603.21 1205.45,610.01 1189.50,615.53">
        <lane id="-122_0" index="0" speed="13.89" length="177.92" shape="1325.00,492.12 1323.87,495.24 1316.82,510.72 1308.53,525.58 1299.07,539.71 1288.49,553.04 1276.88,565.46 1264.30,576.91 1250.84,587.30 1236.57,596.57 1221.60,604.65 1206.03,611.50 1201.78,612.97"/>
    </edge>
    <edge id="-1371" from="1370" to="653" priority="-1" shape="619.70,279.54 616.20,260.52 615.01,241.22 616.16,221.91 619.62,202.89 625.34,184.42 633.24,166.76 643.20,150.19 655.09,134.94 668.72,121.23 683.91,109.25 700.42,99.19 718.03,91.19">
        <lane id="-1371_0" index="0" speed="13.89" length="217.10" shape="615.23,264.08 614.61,260.71 613.41,241.22 614.57,221.72 618.06,202.51 623.84,183.85 631.82,166.02 641.88,149.28 653.89,133.88 667.65,120.03 683.00,107.93 699.67,97.77 716.39,90.18"/>
    </edge>
    <edge id="-1382" from="1381" to="294" priority="-1" shape="1428.66,822.22 1431.29,829.35 1433.51,836.61 1435.33,843.99 1436.73,851.45 1437.71,858.98 1438.27,866.56 1438.41,874.15 1438.12,881.74 1437.42,889.30 1436.29,896.81 1434.74,904.25 1432.78,911.59">
        <lane id="-1382_0" index="0" speed="13.89" length="71.75" shape="1435.90,839.64 1436.89,843.65 1438.31,851.20 1439.30,858.82 1439.87,866.49 1440.01,874.17 1439.72,881.84 1439.01,889.49 1437.87,897.09 1436.30,904.62 1434.71,910.55"/>
    </edge>
    <edge id="-1397" from="1396" to="863" priority="-1" shape="420.76,586.31 441.60,580.40 461.87,572.75 481.42,563.41 500.10,552.44 517.79,539.92 534.35,525.96 549.67,510.63 563.63,494.07 576.14,476.38 587.10,457.69 596.44,438.14 604.09,417.87">
        <lane id="-1397_0" index="0" speed="13.89" length="243.21" shape="432.82,581.23 441.10,578.88 461.24,571.28 480.67,562.00 499.23,551.09 516.81,538.65 533.27,524.78 548.49,509.55 562.36,493.09 574.79,475.51 585.69,456.94 594.97,437.51 601.78,419.45"/>
    </edge>
    <edge id="-1400" from="1370" to="609" priority="-1" shape="619.70,279.54 628.50,277.97 637.38,276.93 646.30,276.42 655.24,276.45 664.17,277.01 673.04,278.10 681.83,279.73 690.51,281.88 699.04,284.54 707.40,287.72 715.55,291.38 723.47,295.53">
        <lane id="-1400_0" index="0" speed="13.89" length="81.55" shape="632.43,275.90 637.24,275.34 646.26,274.82 655.29,274.85 664.32,275.42 673.28,276.52 682.17,278.17 690.94,280.34 699.56,283.03 708.01,286.24 712.05,288.05"/>
    </edge>
    <edge id="-1422" from="1421" to="1370" priority="-1" shape="432.67,261.92 448.24,258.40 464.00,255.78 479.87,254.07 495.82,253.28 511.79,253.40 527.72,254.44 543.57,256.39 559.28,259.26 574.79,263.01 590.07,267.66 605.06,273.17 619.70,279.54">
        <lane id="-1422_0" index="0" speed="13.89" length="176.27" shape="432.65,260.28 447.93,256.83 463.78,254.19 479.74,252.47 495.79,251.68 511.85,251.80 527.87,252.85 543.81,254.81 559.61,257.69 575.21,261.47 590.58,266.14 605.66,271.68"/>
    </edge>
    <edge id="-146" from="145" to="16" priority="-1" shape="980.96,597.93 996.81,587.24 1013.86,578.57 1031.85,572.07 1050.49,567.83 1069.52,565.90 1088.64,566.34 1107.56,569.12 1126.00,574.20 1143.67,581.51 1160.31,590.93 1175.66,602.33 1189.50,615.53">
        <lane id="-146_0" index="0" speed="13.89" length="209.02" shape="989.40,590.31 996.00,585.86 1013.22,577.10 1031.40,570.53 1050.23,566.25 1069.46,564.30 1088.78,564.74 1107.89,567.55 1126.52,572.68 1144.37,580.07 1161.18,589.59 1176.69,601.10 1182.37,606.52"/>
    </edge>
    <edge id="-1532" from="1531" to="844" priority="-1" shape="207.89,1006.18 209.12,998.49 211.10,990.96 213.78,983.65 217.17,976.64 221.21,969.98 225.88,963.75 231.12,957.99 236.90,952.77 243.16,948.14 249.83,944.12 256.86,940.78 264.18,938.12">
        <lane id="-1532_0" index="0" speed="13.89" length="95.02" shape="206.31,1005.93 207.55,998.16 209.57,990.48 212.31,983.02 215.76,975.88 219.88,969.08 224.65,962.73 229.99,956.86 235.89,951.53 242.27,946.81 249.07,942.71 256.24,939.30 263.51,936.66"/>
    </edge>
    <edge id="-1534" from="804" to="1131" priority="-1" shape="465.85,859.07 473.47,851.76 481.48,844.89 489.88,838.49 498.63,832.57 507.69,827.16 517.05,822.27 526.67,817.92 536.52,814.12 546.57,810.89 556.79,808.24 567.15,806.16 577.60,804.68">
        <lane id="-1534_0" index="0" speed="13.89" length="97.44" shape="472.83,850.20 480.47,843.65 488.95,837.19 497.77,831.22 506.91,825.76 516.35,820.83 526.05,816.44 535.99,812.61 546.12,809.35 556.43,806.68 558.57,806.25"/>
    </edge>
    <edge id="-154" from="153" to="121" priority="-1" shape="1158.03,342.01 1168.23,357.49 1179.29,372.37 1191.18,386.60 1203.85,400.13 1217.26,412.93 1231.37,424.95 1246.15,436.15 1261.53,446.50 1277.47,455.97 1293.92,464.52 1310.82,472.13 1328.13,478.77">
        <lane id="-154_0" index="0" speed="13.89" length="195.33" shape="1166.52,351.99 1169.54,356.57 1180.55,371.38 1192.38,385.54 1204.99,399.00 1218.33,411.74 1232.37,423.70 1247.08,434.85 1262.39,445.15 1278.25,454.57 1294.62,463.08 1311.44,470.65 1316.44,472.57"/>
    </edge>
    <edge id="-1552" from="1551" to="1131" priority="-1" shape="460.55,640.68 464.11,657.68 468.93,674.37 475.00,690.64 482.27,706.42 490.70,721.60 500.26,736.11 510.87,749.86 522.49,762.77 535.04,774.78 548.47,785.80 562.68,795.79 577.60,804.68">
        <lane id="-1552_0" index="0" speed="13.89" length="188.04" shape="462.12,640.35 465.66,657.29 470.45,673.87 476.48,690.02 483.70,705.70 492.07,720.77 501.56,735.18 512.10,748.83 523.64,761.66 536.10,773.58 549.44,784.53 562.11,793.43"/>
    </edge>
    <edge id="-1556" from="1555" to="1381" priority="-1" shape="1453.92,683.36 1445.96,692.87 1438.92,703.09 1432.88,713.92 1427.88,725.27 1423.96,737.04 1421.17,749.13 1419.53,761.43 1419.04,773.82 1419.73,786.21 1421.57,798.47 1424.56,810.51 1428.66,822.22">
        <lane id="-1556_0" index="0" speed="13.89" length="136.03" shape="1455.15,684.39 1447.24,693.84 1440.28,703.94 1434.31,714.63 1429.37,725.85 1425.50,737.47 1422.75,749.42 1421.13,761.57 1420.64,773.81 1421.32,786.05 1423.14,798.16 1426.09,810.05 1426.48,811.15"/>
    </edge>
    <edge id="-1560" from="1559" to="1381" priority="-1" shape="1636.83,823.65 1620.91,832.73 1604.19,840.24 1586.84,846.14 1569.00,850.34 1550.85,852.84 1532.53,853.58 1514.23,852.58 1496.11,849.84 1478.34,845.39 1461.06,839.26 1444.46,831.51 1428.66,822.22">
        <lane id="-1560_0" index="0" speed="13.89" length="202.75" shape="1637.62,825.04 1621.64,834.16 1604.78,841.73 1587.28,847.68 1569.29,851.91 1550.99,854.44 1532.52,855.18 1514.07,854.17 1495.80,851.41 1477.88,846.92 1460.45,840.74 1444.12,833.12"/>
    </edge>
    <edge id="-158" from="157" to="121" priority="-1" shape="1405.48,559.24 1401.51,550.60 1397.02,542.21 1392.03,534.12 1386.55,526.34 1380.62,518.91 1374.24,511.86 1367.44,505.21 1360.25,498.98 1352.70,493.20 1344.81,487.90 1336.61,483.08 1328.13,478.77">
        <lane id="-158_0" index="0" speed="13.89" length="91.56" shape="1402.38,556.33 1400.08,551.31 1395.63,543.01 1390.69,535.00 1385.27,527.30 1379.40,519.95 1373.09,512.97 1366.36,506.39 1359.24,500.22 1351.77,494.50 1343.96,489.25 1342.82,488.58"/>
    </edge>
    <edge id="-1594" from="1593" to="210" priority="-1" shape="1040.33,513.08 1042.46,505.38 1045.22,497.87 1048.57,490.62 1052.51,483.66 1057.00,477.05 1062.01,470.82 1067.51,465.02 1073.46,459.69 1079.83,454.86 1086.57,450.57 1093.64,446.83 1100.99,443.69">
        <lane id="-1594_0" index="0" speed="13.89" length="66.53" shape="1038.79,512.65 1040.94,504.89 1043.74,497.26 1047.15,489.89 1051.15,482.81 1055.71,476.10 1060.80,469.77 1066.39,463.87 1072.44,458.45 1073.72,457.48"/>
    </edge>
    <edge id="-1598" from="1597" to="1396" priority="-1" shape="365.50,788.68 378.67,775.72 390.53,761.56 400.99,746.33 409.94,730.17 417.31,713.23 423.02,695.66 427.03,677.62 429.30,659.29 429.80,640.82 428.53,622.39 425.51,604.16 420.76,586.31">
        <lane id="-1598_0" index="0" speed="13.89" length="204.34" shape="366.29,785.66 377.49,774.63 389.25,760.59 399.63,745.49 408.50,729.46 415.81,712.66 421.47,695.24 425.45,677.35 427.70,659.17 428.20,640.85 426.94,622.58 423.94,604.50 422.55,599.27"/>
    </edge>
    <edge id="-1604" from="1603" to="1396" priority="-1" shape="315.05,433.69 316.78,449.85 319.97,465.80 324.59,481.38 330.61,496.49 337.96,510.98 346.60,524.75 356.46,537.68 367.44,549.67 379.47,560.61 392.43,570.42 406.24,579.01 420.76,586.31">
        <lane id="-1604_0" index="0" speed="13.89" length="170.94" shape="317.84,444.72 318.36,449.61 321.52,465.41 326.10,480.86 332.07,495.83 339.35,510.19 347.92,523.84 357.69,536.65 368.57,548.54 380.49,559.38 393.34,569.10 407.02,577.61 411.40,579.82"/>
    </edge>
    <edge id="-17" from="16" to="1" priority="-1" shape="1189.50,615.53 1195.03,635.22 1198.34,655.39 1199.40,675.82 1198.18,696.23 1194.70,716.38 1189.01,736.02 1181.17,754.91 1171.29,772.81 1159.48,789.50 1145.89,804.78 1130.69,818.46 1114.07,830.37">
        <lane id="-17_0" index="0" speed="13.89" length="223.53" shape="1194.40,627.07 1196.59,634.87 1199.93,655.22 1201.00,675.83 1199.77,696.41 1196.26,716.74 1190.52,736.55 1182.61,755.61 1172.65,773.66 1160.73,790.50 1147.03,805.91 1131.69,819.71 1124.24,825.05"/>
    </edge>
    <edge id="-1710" from="1603" to="1421" priority="-1" shape="315.05,433.69 316.25,415.36 319.22,397.24 323.94,379.48 330.36,362.28 338.42,345.77 348.05,330.13 359.15,315.50 371.62,302.01 385.35,289.80 400.19,278.99 416.01,269.66 432.67,261.92">
        <lane id="-1710_0" index="0" speed="13.89" length="205.37" shape="314.53,417.21 314.66,415.18 317.65,396.90 322.41,378.99 328.89,361.65 337.02,345.00 346.73,329.22 357.92,314.47 370.50,300.87 384.34,288.55 399.31,277.65 415.26,268.24 431.69,260.61"/>
    </edge>
    <edge id="-178" from="177" to="121" priority="-1" shape="1449.36,360.10 1444.28,373.90 1438.11,387.24 1430.89,400.04 1422.66,412.22 1413.47,423.70 1403.39,434.39 1392.48,444.24 1380.81,453.19 1368.46,461.16 1355.50,468.11 1342.03,473.99 1328.13,478.77">
        <lane id="-178_0" index="0" speed="13.89" length="159.46" shape="1450.58,361.42 1445.76,374.51 1439.54,387.97 1432.25,400.88 1423.95,413.17 1414.68,424.75 1404.51,435.53 1393.50,445.47 1381.73,454.50 1369.27,462.54 1356.20,469.55 1345.17,474.37"/>
    </edge>
    <edge id="-180" from="179" to="145" priority="-1" shape="813.46,433.72 817.18,454.49 823.20,474.71 831.45,494.13 841.83,512.51 854.21,529.60 868.42,545.19 884.29,559.09 901.63,571.13 920.20,581.14 939.78,589.01 960.12,594.63 980.96,597.93">
        <lane id="-180_0" index="0" speed="13.89" length="204.07" shape="817.56,447.54 818.74,454.12 824.71,474.17 832.89,493.42 843.18,511.64 855.45,528.59 869.54,544.05 885.28,557.83 902.47,569.76 920.88,579.69 940.29,587.49 949.06,589.91"/>
    </edge>
    <edge id="-1830" from="1829" to="192" priority="-1" shape="1336.11,155.47 1321.58,167.82 1306.35,179.28 1290.46,189.83 1273.98,199.41 1256.96,208.00 1239.46,215.57 1221.55,222.09 1203.28,227.54 1184.71,231.90 1165.93,235.14 1146.98,237.28 1127.94,238.28">
        <lane id="-1830_0" index="0" speed="13.89" length="205.28" shape="1327.45,164.93 1322.58,169.07 1307.27,180.59 1291.31,191.19 1274.74,200.82 1257.64,209.45 1240.05,217.06 1222.05,223.61 1203.69,229.09 1185.03,233.47 1166.16,236.72 1147.11,238.88 1139.84,239.26"/>
    </edge>
    <edge id="-1832" from="1831" to="192" priority="-1" shape="1030.76,160.01 1034.84,170.17 1039.85,179.91 1045.74,189.15 1052.46,197.80 1059.95,205.79 1068.16,213.04 1077.00,219.51 1086.40,225.13 1096.28,229.85 1106.56,233.64 1117.14,236.46 1127.94,238.28">
        <lane id="-1832_0" index="0" speed="13.89" length="117.95" shape="1032.24,159.41 1036.30,169.50 1041.24,179.11 1047.05,188.23 1053.68,196.76 1061.07,204.64 1069.16,211.79 1077.88,218.17 1087.16,223.72 1096.90,228.37 1107.04,232.11 1116.55,234.65"/>
    </edge>
    <edge id="-188" from="187" to="145" priority="-1" shape="830.99,719.49 836.04,702.99 842.83,687.12 851.30,672.08 861.33,658.04 872.81,645.16 885.61,633.59 899.58,623.46 914.56,614.89 930.38,607.98 946.84,602.82 963.77,599.45 980.96,597.93">
        <lane id="-188_0" index="0" speed="13.89" length="161.91" shape="833.61,705.47 834.54,702.44 841.39,686.41 849.95,671.22 860.08,657.04 871.67,644.03 884.60,632.35 898.71,622.11 913.84,613.46 929.82,606.48 946.44,601.27 948.27,600.90"/>
    </edge>
    <edge id="-190" from="187" to="4" priority="-1" shape="830.99,719.49 835.60,738.98 842.11,757.92 850.46,776.12 860.57,793.41 872.34,809.61 885.66,824.57 900.39,838.14 916.38,850.18 933.49,860.59 951.55,869.25 970.37,876.09 989.78,881.03">
        <lane id="-190_0" index="0" speed="13.89" length="208.03" shape="836.41,735.44 837.14,738.53 843.60,757.32 851.88,775.38 861.91,792.53 873.59,808.61 886.80,823.45 901.42,836.91 917.28,848.85 934.25,859.18 952.17,867.77 970.84,874.56 976.83,876.08"/>
    </edge>
    <edge id="-193" from="192" to="153" priority="-1" shape="1127.94,238.28 1127.40,247.47 1127.43,256.68 1128.03,265.88 1129.19,275.01 1130.93,284.06 1133.22,292.98 1136.06,301.74 1139.43,310.31 1143.34,318.65 1147.75,326.74 1152.65,334.53 1158.03,342.01">
        <lane id="-193_0" index="0" speed="13.89" length="84.04" shape="1129.01,250.20 1129.03,256.63 1129.62,265.73 1130.77,274.76 1132.49,283.71 1134.76,292.53 1137.57,301.20 1140.90,309.68 1144.77,317.93 1149.13,325.93 1151.64,329.93"/>
    </edge>
    <edge id="-1935" from="1829" to="177" priority="-1" shape="1336.11,155.47 1351.35,168.42 1365.71,182.34 1379.13,197.17 1391.54,212.85 1402.90,229.31 1413.16,246.48 1422.26,264.29 1430.18,282.66 1436.87,301.50 1442.32,320.75 1446.48,340.31 1449.36,360.10">
        <lane id="-1935_0" index="0" speed="13.89" length="226.41" shape="1347.76,163.27 1352.43,167.23 1366.86,181.23 1380.35,196.14 1392.83,211.90 1404.25,228.44 1414.56,245.70 1423.71,263.61 1431.67,282.07 1438.40,301.01 1443.87,320.37 1448.06,340.03 1450.83,359.07"/>
    </edge>
    <edge id="-1937" from="804" to="1597" priority="-1" shape="465.85,859.07 455.72,856.42 445.78,853.12 436.07,849.18 426.64,844.62 417.52,839.47 408.76,833.73 400.38,827.44 392.43,820.63 384.94,813.31 377.93,805.53 371.44,797.30 365.50,788.68">
        <lane id="-1937_0" index="0" speed="13.89" length="113.88" shape="455.52,858.02 455.26,857.95 445.23,854.62 435.42,850.64 425.90,846.04 416.69,840.84 407.84,835.04 399.38,828.69 391.35,821.81 383.79,814.42 376.71,806.56 370.15,798.25 365.71,791.80"/>
    </edge>
    <edge id="-1948" from="1947" to="1603" priority="-1" shape="147.75,392.47 162.36,389.10 177.21,386.98 192.19,386.13 207.18,386.56 222.08,388.27 236.78,391.23 251.18,395.43 265.17,400.85 278.64,407.43 291.51,415.14 303.68,423.91 315.05,433.69">
        <lane id="-1948_0" index="0" speed="13.89" length="149.96" shape="162.12,387.52 177.05,385.39 192.17,384.53 207.29,384.96 222.33,386.69 237.16,389.67 251.69,393.91 265.81,399.38 279.40,406.02 292.39,413.80 303.58,421.87"/>
    </edge>
    <edge id="-2069" from="2068" to="598" priority="-1" shape="999.11,1162.53 981.88,1163.30 964.67,1162.16 947.69,1159.14 931.15,1154.27 915.25,1147.60 900.17,1139.23 886.11,1129.25 873.23,1117.78 861.69,1104.96 851.63,1090.95 843.18,1075.92 836.43,1060.05">
        <lane id="-2069_0" index="0" speed="13.89" length="182.69" shape="984.19,1164.80 981.86,1164.90 964.48,1163.75 947.32,1160.70 930.61,1155.78 914.55,1149.04 899.32,1140.59 885.11,1130.50 872.10,1118.92 860.44,1105.96 850.28,1091.81 841.74,1076.63 839.34,1070.97"/>
    </edge>
    <edge id="-2073" from="2072" to="1829" priority="-1" shape="1380.23,69.79 1379.89,78.12 1378.89,86.40 1377.24,94.57 1374.96,102.59 1372.04,110.40 1368.52,117.96 1364.41,125.22 1359.75,132.13 1354.55,138.65 1348.85,144.73 1342.69,150.35 1336.11,155.47">
        <lane id="-2073_0" index="0" speed="13.89" length="87.51" shape="1381.83,69.86 1381.49,78.25 1380.47,86.65 1378.80,94.95 1376.48,103.09 1373.52,111.02 1369.94,118.69 1365.77,126.06 1361.04,133.08 1355.76,139.70 1349.97,145.87 1347.81,147.84"/>
    </edge>
    <edge id="-211" from="210" to="153" priority="-1" shape="1100.99,443.69 1100.71,433.40 1101.43,423.13 1103.16,412.98 1105.86,403.05 1109.53,393.43 1114.12,384.22 1119.59,375.50 1125.89,367.35 1132.95,359.86 1140.71,353.10 1149.10,347.13 1158.03,342.01">
        <lane id="-211_0" index="0" speed="13.89" length="98.98" shape="1099.27,431.02 1099.84,422.94 1101.60,412.63 1104.34,402.55 1108.06,392.79 1112.72,383.44 1118.28,374.58 1124.67,366.31 1131.84,358.71 1139.72,351.84 1145.65,347.62"/>
    </edge>
    <edge id="-2182" from="2181" to="1947" priority="-1" shape="0.00,245.63 15.86,253.53 31.23,262.33 46.06,272.02 60.30,282.55 73.91,293.89 86.83,306.01 99.03,318.86 110.46,332.39 121.08,346.57 130.85,361.35 139.76,376.66 147.75,392.47">
        <lane id="-2182_0" index="0" speed="13.89" length="194.28" shape="0.71,244.20 16.61,252.12 32.07,260.96 46.97,270.71 61.29,281.29 74.97,292.69 87.96,304.87 100.22,317.79 111.71,331.39 122.39,345.65 132.21,360.51 140.38,374.55"/>
    </edge>
    <edge id="-2186" from="2185" to="1947" priority="-1" shape="148.33,608.02 160.62,592.63 170.92,575.85 179.09,557.94 185.00,539.16 188.56,519.79 189.72,500.13 188.46,480.48 184.79,461.14 178.78,442.39 170.52,424.51 160.12,407.79 147.75,392.47">
        <lane id="-2186_0" index="0" speed="13.89" length="219.01" shape="147.08,607.02 159.31,591.71 169.51,575.10 177.59,557.37 183.44,538.77 186.97,519.60 188.12,500.13 186.87,480.68 183.24,461.53 177.29,442.97 169.11,425.27 158.81,408.72 156.00,405.23"/>
    </edge>
    <edge id="-221" from="220" to="179" priority="-1" shape="936.88,372.40 930.67,383.00 923.39,392.88 915.10,401.95 905.90,410.09 895.90,417.22 885.20,423.26 873.93,428.13 862.21,431.80 850.17,434.21 837.94,435.34 825.66,435.18 813.46,433.72">
        <lane id="-221_0" index="0" speed="13.89" length="119.67" shape="930.30,386.20 924.63,393.90 916.22,403.09 906.90,411.34 896.76,418.57 885.91,424.70 874.49,429.63 862.61,433.35 850.40,435.80 838.00,436.94 827.50,436.80"/>
    </edge>
    <edge id="-2232" from="2231" to="1947" priority="-1" shape="199.89,299.09 193.21,305.25 186.89,311.79 180.95,318.68 175.43,325.90 170.33,333.42 165.67,341.23 161.47,349.29 157.74,357.58 154.49,366.07 151.74,374.74 149.49,383.55 147.75,392.47">
        <lane id="-2232_0" index="0" speed="13.89" length="88.76" shape="200.97,300.27 194.33,306.39 188.07,312.87 182.19,319.69 176.73,326.84 171.68,334.28 167.07,342.01 162.91,349.99 159.22,358.19 156.00,366.60 153.67,373.96"/>
    </edge>
    <edge id="-2241" from="2240" to="766" priority="-1" shape="744.14,1285.99 741.01,1272.41 736.51,1259.21 730.70,1246.54 723.63,1234.53 715.38,1223.30 706.02,1212.96 695.67,1203.63 684.42,1195.40 672.39,1188.36 659.70,1182.58 646.50,1178.11 632.91,1175.01">
        <lane id="-2241_0" index="0" speed="13.89" length="149.86" shape="742.58,1286.35 739.47,1272.85 735.02,1259.80 729.28,1247.28 722.29,1235.41 714.14,1224.31 704.89,1214.09 694.66,1204.87 683.54,1196.74 671.65,1189.78 659.11,1184.07 647.73,1180.22"/>
    </edge>
    <edge id="-2253" from="2252" to="766" priority="-1" shape="498.96,1311.82 514.26,1305.63 529.05,1298.32 543.25,1289.92 556.78,1280.48 569.58,1270.06 581.55,1258.71 592.65,1246.49 602.80,1233.48 611.95,1219.75 620.05,1205.38 627.05,1190.43 632.91,1175.01">
        <lane id="-2253_0" index="0" speed="13.89" length="181.84" shape="498.36,1310.34 513.60,1304.17 528.29,1296.91 542.38,1288.57 555.82,1279.20 568.52,1268.86 580.41,1257.59 591.43,1245.46 601.50,1232.54 610.59,1218.91 618.63,1204.65 625.58,1189.81 626.14,1188.32"/>
    </edge>
    <edge id="-2271" from="2270" to="2068" priority="-1" shape="1218.87,1099.14 1206.54,1115.85 1192.31,1130.98 1176.39,1144.32 1159.00,1155.67 1140.39,1164.88 1120.81,1171.81 1100.55,1176.37 1079.89,1178.49 1059.12,1178.14 1038.55,1175.34 1018.45,1170.11 999.11,1162.53">
        <lane id="-2271_0" index="0" speed="13.89" length="238.16" shape="1220.16,1100.09 1207.77,1116.88 1193.41,1132.15 1177.34,1145.61 1159.79,1157.06 1141.01,1166.36 1121.25,1173.35 1100.81,1177.95 1079.96,1180.09 1059.00,1179.74 1038.24,1176.91 1017.95,1171.63 1010.77,1168.82"/>
    </edge>
    <edge id="-2277" from="2276" to="2068" priority="-1" shape="985.64,1315.71 982.88,1302.96 980.83,1290.08 979.48,1277.10 978.84,1264.07 978.92,1251.03 979.71,1238.01 981.20,1225.05 983.41,1212.19 986.31,1199.47 989.90,1186.93 994.17,1174.60 999.11,1162.53">
        <lane id="-2277_0" index="0" speed="13.89" length="142.50" shape="984.08,1316.05 981.31,1303.26 979.24,1290.29 977.88,1277.22 977.24,1264.10 977.32,1250.98 978.12,1237.87 979.62,1224.82 981.84,1211.88 984.76,1199.07 988.37,1186.45 992.04,1175.85"/>
    </edge>
    <edge id="-231" from="230" to="179" priority="-1" shape="711.90,508.59 717.09,498.97 723.03,489.80 729.68,481.13 737.01,473.02 744.97,465.53 753.50,458.70 762.55,452.57 772.06,447.19 781.97,442.59 792.22,438.79 802.74,435.83 813.46,433.72">
        <lane id="-231_0" index="0" speed="13.89" length="118.46" shape="710.89,507.09 715.71,498.15 721.72,488.88 728.45,480.11 735.87,471.90 743.92,464.32 752.55,457.41 761.71,451.21 771.33,445.77 781.35,441.11 791.72,437.27 800.19,434.89"/>
    </edge>
    <edge id="-232" from="230" to="187" priority="-1" shape="711.90,508.59 712.24,529.79 714.50,550.87 718.65,571.67 724.67,592.00 732.50,611.71 742.08,630.62 753.33,648.60 766.16,665.48 780.46,681.13 796.12,695.43 813.01,708.25 830.99,719.49">
        <lane id="-232_0" index="0" speed="13.89" length="237.85" shape="713.51,509.40 713.84,529.69 716.08,550.63 720.20,571.29 726.18,591.48 733.96,611.05 743.47,629.83 754.65,647.69 767.39,664.45 781.59,680.00 797.15,694.20 813.92,706.93 819.82,710.62"/>
    </edge>
    <edge id="-234" from="233" to="187" priority="-1" shape="735.33,750.32 743.96,752.95 752.82,754.62 761.81,755.30 770.82,754.98 779.75,753.66 788.47,751.38 796.89,748.14 804.89,744.00 812.40,738.99 819.30,733.19 825.53,726.66 830.99,719.49">
        <lane id="-234_0" index="0" speed="13.89" length="74.17" shape="750.63,752.58 753.03,753.03 761.84,753.70 770.67,753.38 779.43,752.09 787.98,749.85 796.23,746.68 804.08,742.62 811.44,737.71 818.20,732.02 818.89,731.30"/>
    </edge>
    <edge id="-238" from="220" to="210" priority="-1" shape="936.88,372.40 945.45,385.92 955.43,398.44 966.70,409.80 979.14,419.88 992.60,428.55 1006.92,435.71 1021.92,441.29 1037.44,445.20 1053.30,447.42 1069.30,447.91 1085.26,446.66 1100.99,443.69">
        <lane id="-238_0" index="0" speed="13.89" length="144.28" shape="946.40,384.42 946.76,384.99 956.63,397.37 967.77,408.61 980.08,418.58 993.39,427.16 1007.56,434.24 1022.40,439.76 1037.75,443.63 1053.44,445.82 1069.26,446.31 1070.35,446.22"/>
    </edge>
    <edge id="-264" from="263" to="2" priority="-1" shape="1241.24,906.58 1232.96,912.17 1224.24,917.05 1215.15,921.20 1205.75,924.58 1196.09,927.17 1186.26,928.95 1176.32,929.92 1166.33,930.05 1156.36,929.36 1146.48,927.85 1136.76,925.52 1127.27,922.40">
        <lane id="-264_0" index="0" speed="13.89" length="92.26" shape="1226.55,917.59 1224.96,918.48 1215.75,922.68 1206.23,926.11 1196.44,928.73 1186.48,930.54 1176.41,931.52 1166.29,931.65 1156.18,930.95 1146.17,929.42 1136.99,927.22"/>
    </edge>
    <edge id="-275" from="274" to="263" priority="-1" shape="1253.60,1062.78 1248.35,1050.52 1243.84,1037.97 1240.08,1025.18 1237.08,1012.19 1234.86,999.04 1233.41,985.79 1232.76,972.47 1232.89,959.14 1233.80,945.84 1235.51,932.61 1237.99,919.51 1241.24,906.58">
        <lane id="-275_0" index="0" speed="13.89" length="142.68" shape="1252.13,1063.41 1246.86,1051.11 1242.32,1038.47 1238.53,1025.59 1235.51,1012.50 1233.27,999.26 1231.81,985.92 1231.16,972.50 1231.29,959.08 1232.21,945.68 1233.93,932.36 1235.50,924.06"/>
    </edge>
    <edge id="-295" from="294" to="263" priority="-1" shape="1432.78,911.59 1417.67,918.59 1402.03,924.31 1385.96,928.70 1369.59,931.73 1353.02,933.38 1336.37,933.64 1319.75,932.51 1303.29,929.99 1287.10,926.11 1271.28,920.89 1255.96,914.36 1241.24,906.58">
        <lane id="-295_0" index="0" speed="13.89" length="185.39" shape="1432.09,913.67 1418.28,920.07 1402.52,925.84 1386.32,930.26 1369.82,933.32 1353.11,934.98 1336.33,935.24 1319.57,934.10 1302.98,931.56 1286.66,927.65 1270.71,922.39 1255.27,915.81 1253.25,914.74"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1" shape="1127.27,922.40 1121.24,916.49 1115.96,909.91 1111.49,902.75 1107.90,895.12 1105.24,887.11 1103.55,878.84 1102.85,870.43 1103.15,862.00 1104.45,853.66 1106.72,845.53 1109.95,837.73 1114.07,830.37">
        <lane id="-3_0" index="0" speed="13.89" length="70.35" shape="1113.92,909.66 1110.08,903.52 1106.41,895.71 1103.69,887.52 1101.96,879.07 1101.25,870.47 1101.55,861.85 1102.88,853.32 1105.20,845.01 1106.24,842.50"/>
    </edge>
    <edge id="-327" from="326" to="263" priority="-1" shape="1275.08,695.76 1284.12,712.86 1291.09,730.90 1295.91,749.63 1298.50,768.80 1298.82,788.14 1296.88,807.39 1292.70,826.27 1286.34,844.54 1277.88,861.93 1267.45,878.22 1255.18,893.17 1241.24,906.58">
        <lane id="-327_0" index="0" speed="13.89" length="218.64" shape="1277.01,695.99 1285.58,712.20 1292.62,730.41 1297.48,749.32 1300.10,768.68 1300.42,788.21 1298.46,807.64 1294.24,826.71 1287.82,845.16 1279.28,862.71 1268.75,879.16 1256.36,894.26 1252.74,897.73"/>
    </edge>
    <edge id="-440" from="157" to="326" priority="-1" shape="1405.48,559.24 1389.06,562.99 1373.14,568.46 1357.88,575.59 1343.46,584.29 1330.05,594.47 1317.79,606.01 1306.82,618.79 1297.26,632.66 1289.23,647.46 1282.81,663.03 1278.08,679.19 1275.08,695.76">
        <lane id="-440_0" index="0" speed="13.89" length="195.17" shape="1402.00,561.68 1389.50,564.53 1373.74,569.95 1358.63,577.00 1344.36,585.62 1331.08,595.69 1318.95,607.12 1308.09,619.77 1298.63,633.50 1290.68,648.15 1284.32,663.56 1279.64,679.56 1276.85,694.96"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1" shape="989.78,881.03 996.62,871.24 1004.44,862.21 1013.16,854.04 1022.69,846.83 1032.91,840.65 1043.72,835.57 1055.00,831.65 1066.63,828.92 1078.49,827.42 1090.43,827.16 1102.33,828.15 1114.07,830.37">
        <lane id="-5_0" index="0" speed="13.89" length="118.53" shape="995.48,870.11 1003.29,861.10 1012.13,852.81 1021.79,845.50 1032.15,839.24 1043.12,834.09 1054.55,830.11 1066.35,827.34 1078.37,825.82 1090.48,825.56 1100.14,826.36"/>
    </edge>
    <edge id="-569" from="568" to="2" priority="-1" shape="939.42,1057.07 945.00,1036.68 953.07,1017.13 963.48,998.73 976.09,981.76 990.71,966.48 1007.09,953.12 1025.01,941.89 1044.17,932.95 1064.29,926.46 1085.06,922.50 1106.16,921.14 1127.27,922.40">
        <lane id="-569_0" index="0" speed="13.89" length="237.35" shape="937.88,1056.65 943.48,1036.16 951.63,1016.43 962.14,997.86 974.87,980.73 989.62,965.30 1006.16,951.82 1024.24,940.48 1043.58,931.46 1063.89,924.91 1084.86,920.91 1106.16,919.54 1108.84,919.70"/>
    </edge>
    <edge id="-577" from="576" to="220" priority="-1" shape="820.69,189.84 825.08,207.73 830.51,225.32 836.99,242.57 844.47,259.39 852.94,275.75 862.36,291.57 872.71,306.81 883.94,321.41 896.01,335.31 908.89,348.48 922.53,360.85 936.88,372.40">
        <lane id="-577_0" index="0" speed="13.89" length="186.53" shape="827.30,209.50 832.02,224.80 838.47,241.96 845.91,258.70 854.34,274.97 863.71,290.71 874.01,305.87 885.18,320.40 897.19,334.23 910.00,347.33 923.57,359.63 927.94,363.15"/>
    </edge>
    <edge id="-580" from="579" to="233" priority="-1" shape="693.03,963.10 703.33,947.57 712.50,931.36 720.51,914.54 727.30,897.19 732.85,879.40 737.13,861.27 740.11,842.88 741.78,824.33 742.14,805.70 741.18,787.09 738.91,768.60 735.33,750.32">
        <lane id="-580_0" index="0" speed="13.89" length="193.95" shape="698.91,951.35 701.97,946.73 711.08,930.62 719.04,913.90 725.79,896.66 731.31,878.98 735.56,860.96 738.52,842.68 740.18,824.24 740.54,805.73 739.59,787.23 737.33,768.85 736.71,765.67"/>
    </edge>
    <edge id="-599" from="598" to="4" priority="-1" shape="836.43,1060.05 853.30,1049.32 869.56,1037.71 885.17,1025.23 900.10,1011.93 914.28,997.85 927.69,983.03 940.28,967.51 952.01,951.33 962.86,934.54 972.79,917.20 981.77,899.34 989.78,881.03">
        <lane id="-599_0" index="0" speed="13.89" length="213.93" shape="845.01,1052.69 852.41,1047.99 868.59,1036.43 884.14,1024.01 899.00,1010.76 913.12,996.74 926.47,981.99 939.01,966.54 950.69,950.43 961.49,933.71 971.38,916.44 980.32,898.66 982.80,893.00"/>
    </edge>
    <edge id="-610" from="609" to="576" priority="-1" shape="723.47,295.53 734.73,290.44 745.59,284.54 755.98,277.86 765.86,270.43 775.17,262.31 783.87,253.53 791.90,244.13 799.21,234.18 805.79,223.71 811.58,212.80 816.55,201.48 820.69,189.84">
        <lane id="-610_0" index="0" speed="13.89" length="114.76" shape="733.34,289.31 734.02,289.01 744.77,283.16 755.07,276.55 764.85,269.19 774.07,261.14 782.69,252.45 790.65,243.14 797.89,233.28 804.40,222.91 810.14,212.10 811.69,208.56"/>
    </edge>
    <edge id="-612" from="611" to="576" priority="-1" shape="913.46,0.00 900.42,12.48 888.20,25.76 876.87,39.81 866.46,54.55 857.01,69.92 848.57,85.88 841.17,102.34 834.84,119.24 829.61,136.51 825.50,154.08 822.52,171.89 820.69,189.84">
        <lane id="-612_0" index="0" speed="13.89" length="189.01" shape="914.57,1.16 901.56,13.60 889.41,26.80 878.15,40.77 867.80,55.43 858.40,70.71 850.01,86.58 842.65,102.95 836.36,119.75 831.16,136.92 827.07,154.39 825.50,163.78"/>
    </edge>
    <edge id="-654" from="653" to="576" priority="-1" shape="718.03,91.19 730.31,93.94 742.26,97.90 753.77,103.02 764.70,109.25 774.97,116.53 784.47,124.79 793.10,133.95 800.79,143.92 807.45,154.60 813.02,165.89 817.45,177.68 820.69,189.84">
        <lane id="-654_0" index="0" speed="13.89" length="125.21" shape="719.43,89.86 730.74,92.40 742.84,96.41 754.49,101.59 765.56,107.90 775.96,115.27 785.58,123.63 794.32,132.91 802.11,143.01 808.85,153.82 814.00,164.26"/>
    </edge>
    <edge id="-757" from="598" to="579" priority="-1" shape="836.43,1060.05 820.66,1061.40 804.85,1060.79 789.23,1058.24 774.04,1053.78 759.52,1047.49 745.89,1039.45 733.35,1029.79 722.09,1018.66 712.30,1006.23 704.11,992.69 697.66,978.24 693.03,963.10">
        <lane id="-757_0" index="0" speed="13.89" length="138.14" shape="825.81,1062.57 820.70,1063.00 804.69,1062.39 788.87,1059.80 773.49,1055.29 758.79,1048.92 744.99,1040.78 732.30,1031.00 720.89,1019.73 710.98,1007.14 708.49,1003.03"/>
    </edge>
    <edge id="-767" from="766" to="579" priority="-1" shape="632.91,1175.01 646.14,1161.06 658.11,1146.01 668.70,1129.97 677.85,1113.06 685.48,1095.41 691.53,1077.16 695.97,1058.45 698.74,1039.42 699.84,1020.23 699.24,1001.01 696.97,981.92 693.03,963.10">
        <lane id="-767_0" index="0" speed="13.89" length="170.54" shape="642.49,1162.58 644.93,1160.01 656.81,1145.07 667.33,1129.15 676.41,1112.36 683.98,1094.84 689.99,1076.72 694.40,1058.15 697.15,1039.26 698.24,1020.21 697.79,1005.91"/>
    </edge>
    <edge id="-779" from="778" to="579" priority="-1" shape="491.45,947.63 507.75,941.08 524.54,935.91 541.70,932.16 559.11,929.85 576.66,929.00 594.22,929.61 611.66,931.68 628.87,935.20 645.73,940.14 662.12,946.47 677.92,954.14 693.03,963.10">
        <lane id="-779_0" index="0" speed="13.89" length="184.30" shape="504.70,940.58 507.22,939.57 524.13,934.36 541.42,930.58 558.97,928.26 576.65,927.40 594.34,928.01 611.92,930.10 629.26,933.65 646.24,938.62 662.76,945.00 678.68,952.73 682.63,955.07"/>
    </edge>
    <edge id="-794" from="793" to="609" priority="-1" shape="677.45,465.29 676.40,450.34 676.25,435.35 677.03,420.39 678.71,405.50 681.29,390.73 684.77,376.16 689.13,361.82 694.35,347.77 700.43,334.07 707.32,320.76 715.01,307.90 723.47,295.53">
        <lane id="-794_0" index="0" speed="13.89" length="142.73" shape="674.70,440.85 674.65,435.32 675.43,420.26 677.13,405.27 679.72,390.41 683.23,375.74 687.61,361.31 692.87,347.17 698.99,333.38 705.92,319.98 713.66,307.04 714.47,305.85"/>
    </edge>
    <edge id="-805" from="804" to="778" priority="-1" shape="465.85,859.07 470.27,865.54 474.31,872.26 477.95,879.20 481.18,886.34 484.00,893.65 486.40,901.11 488.35,908.70 489.87,916.39 490.94,924.15 491.56,931.96 491.73,939.80 491.45,947.63">
        <lane id="-805_0" index="0" speed="13.89" length="68.96" shape="473.32,867.50 475.71,871.48 479.39,878.50 482.66,885.72 485.51,893.12 487.94,900.67 489.91,908.35 491.45,916.13 492.53,923.98 493.16,931.88 493.18,932.77"/>
    </edge>
    <edge id="-813" from="812" to="778" priority="-1" shape="444.80,1078.46 455.75,1071.95 465.80,1064.11 474.79,1055.08 482.57,1044.99 489.02,1034.00 494.05,1022.29 497.57,1010.04 499.52,997.45 499.88,984.71 498.63,972.03 495.81,959.60 491.45,947.63">
        <lane id="-813_0" index="0" speed="13.89" length="134.25" shape="446.86,1075.37 454.85,1070.63 464.74,1062.91 473.58,1054.02 481.24,1044.09 487.59,1033.28 492.54,1021.75 496.00,1009.70 497.92,997.30 498.28,984.77 497.05,972.29 494.37,960.50"/>
    </edge>
    <edge id="-845" from="844" to="778" priority="-1" shape="264.18,938.12 282.65,932.03 301.48,927.17 320.59,923.55 339.90,921.19 359.31,920.09 378.76,920.27 398.16,921.72 417.41,924.43 436.45,928.40 455.19,933.60 473.55,940.02 491.45,947.63">
        <lane id="-845_0" index="0" speed="13.89" length="219.75" shape="263.80,936.56 282.20,930.49 301.13,925.61 320.34,921.97 339.76,919.60 359.27,918.49 378.83,918.67 398.33,920.13 417.69,922.85 436.83,926.84 455.67,932.07 474.13,938.53 478.59,940.42"/>
    </edge>
    <edge id="-864" from="863" to="793" priority="-1" shape="604.09,417.87 611.80,418.12 619.45,419.13 626.97,420.88 634.28,423.37 641.30,426.56 647.98,430.42 654.25,434.93 660.04,440.02 665.31,445.67 669.99,451.80 674.05,458.36 677.45,465.29">
        <lane id="-864_0" index="0" speed="13.89" length="67.30" shape="606.43,416.35 611.93,416.52 619.74,417.55 627.41,419.34 634.87,421.88 642.03,425.14 648.85,429.07 655.25,433.68 661.16,438.87 665.71,443.75"/>
    </edge>
    <edge id="-890" from="889" to="793" priority="-1" shape="530.82,587.08 545.68,580.76 560.19,573.66 574.31,565.80 587.98,557.21 601.19,547.91 613.88,537.92 626.03,527.27 637.60,516.00 648.55,504.13 658.87,491.70 668.51,478.74 677.45,465.29">
        <lane id="-890_0" index="0" speed="13.89" length="172.80" shape="537.79,582.38 545.01,579.30 559.45,572.24 573.49,564.42 587.09,555.88 600.23,546.63 612.86,536.69 624.94,526.09 636.45,514.88 647.35,503.08 657.61,490.71 667.20,477.82 669.56,474.26"/>
    </edge>
    <edge id="-996" from="812" to="766" priority="-1" shape="444.80,1078.46 455.00,1093.99 466.61,1108.49 479.52,1121.85 493.63,1133.93 508.80,1144.65 524.91,1153.90 541.82,1161.60 559.37,1167.68 577.42,1172.09 595.80,1174.80 614.35,1175.78 632.91,1175.01">
        <lane id="-996_0" index="0" speed="13.89" length="203.08" shape="447.97,1080.38 456.30,1093.05 467.81,1107.43 480.62,1120.68 494.61,1132.67 509.66,1143.30 525.64,1152.48 542.41,1160.11 559.82,1166.14 577.73,1170.52 595.96,1173.21 614.36,1174.18 618.00,1174.03"/>
    </edge>
    <edge id="1006" from="233" to="1005" priority="-1" shape="735.33,750.32 727.91,754.13 720.07,756.99 711.94,758.87 703.65,759.73 695.31,759.57 687.05,758.39 679.00,756.20 671.28,753.04 664.01,748.95 657.30,744.00 651.24,738.26 645.94,731.82">
        <lane id="1006_0" index="0" speed="13.89" length="70.59" shape="723.09,757.59 720.53,758.53 712.20,760.45 703.72,761.33 695.18,761.17 686.73,759.96 678.48,757.72 670.58,754.48 663.14,750.30 656.63,745.49"/>
    </edge>
    <edge id="1119" from="889" to="1005" priority="-1" shape="530.82,587.08 546.31,592.51 561.16,599.50 575.22,607.96 588.35,617.81 600.41,628.94 611.27,641.25 620.81,654.60 628.95,668.85 635.59,683.86 640.67,699.46 644.13,715.51 645.94,731.82">
        <lane id="1119_0" index="0" speed="13.89" length="179.53" shape="539.14,588.30 546.92,591.03 561.92,598.09 576.11,606.63 589.38,616.58 601.56,627.82 612.52,640.25 622.16,653.74 630.38,668.13 637.09,683.29 642.22,699.04 645.71,715.25 646.32,720.76"/>
    </edge>
    <edge id="1132" from="1005" to="1131" priority="-1" shape="645.94,731.82 644.82,740.76 642.69,749.51 639.57,757.97 635.51,766.01 630.56,773.54 624.78,780.45 618.25,786.66 611.05,792.08 603.29,796.65 595.05,800.30 586.45,802.99 577.60,804.68">
        <lane id="1132_0" index="0" speed="13.89" length="81.49" shape="644.43,749.14 644.22,749.98 641.04,758.61 636.90,766.81 631.85,774.50 625.95,781.55 619.29,787.88 611.94,793.41 604.02,798.08 595.61,801.80 588.86,803.91"/>
    </edge>
    <edge id="122" from="16" to="121" priority="-1" shape="1189.50,615.53 1205.45,610.01 1220.90,603.21 1235.75,595.19 1249.91,585.99 1263.27,575.68 1275.76,564.32 1287.28,551.99 1297.78,538.77 1307.16,524.74 1315.39,510.00 1322.39,494.64 1328.13,478.77">
        <lane id="122_0" index="0" speed="13.89" length="175.07" shape="1200.73,609.95 1204.87,608.52 1220.20,601.77 1234.93,593.81 1248.98,584.68 1262.24,574.45 1274.64,563.18 1286.07,550.94 1296.49,537.83 1305.79,523.90 1313.96,509.28 1320.91,494.04 1321.99,491.03"/>
    </edge>
    <edge id="1371" from="653" to="1370" priority="-1" shape="718.03,91.19 700.42,99.19 683.91,109.25 668.72,121.23 655.09,134.94 643.20,150.19 633.24,166.76 625.34,184.42 619.62,202.89 616.16,221.91 615.01,241.22 616.20,260.52 619.70,279.54">
        <lane id="1371_0" index="0" speed="13.89" length="212.85" shape="717.72,93.09 701.17,100.61 684.82,110.57 669.79,122.43 656.29,136.00 644.52,151.10 634.66,167.50 626.84,184.99 621.18,203.27 617.75,222.10 616.61,241.22 617.79,260.33 618.38,263.50"/>
    </edge>
    <edge id="1382" from="294" to="1381" priority="-1" shape="1432.78,911.59 1434.74,904.25 1436.29,896.81 1437.42,889.30 1438.12,881.74 1438.41,874.15 1438.27,866.56 1437.71,858.98 1436.73,851.45 1435.33,843.99 1433.51,836.61 1431.29,829.35 1428.66,822.22">
        <lane id="1382_0" index="0" speed="13.89" length="69.78" shape="1431.62,909.73 1433.18,903.88 1434.71,896.53 1435.83,889.11 1436.52,881.64 1436.81,874.13 1436.67,866.63 1436.12,859.14 1435.15,851.70 1433.77,844.33 1432.88,840.75"/>
    </edge>
    <edge id="1397" from="863" to="1396" priority="-1" shape="604.09,417.87 596.44,438.14 587.10,457.69 576.14,476.38 563.63,494.07 549.67,510.63 534.35,525.96 517.79,539.92 500.10,552.44 481.42,563.41 461.87,572.75 441.60,580.40 420.76,586.31">
        <lane id="1397_0" index="0" speed="13.89" length="246.20" shape="604.78,420.58 597.91,438.77 588.51,458.44 577.49,477.25 564.90,495.05 550.85,511.71 535.43,527.14 518.77,541.19 500.97,553.79 482.17,564.82 462.50,574.22 442.10,581.92 433.69,584.31"/>
    </edge>
    <edge id="1400" from="609" to="1370" priority="-1" shape="723.47,295.53 715.55,291.38 707.40,287.72 699.04,284.54 690.51,281.88 681.83,279.73 673.04,278.10 664.17,277.01 655.24,276.45 646.30,276.42 637.38,276.93 628.50,277.97 619.70,279.54">
        <lane id="1400_0" index="0" speed="13.89" length="79.44" shape="710.56,290.89 706.79,289.20 698.52,286.05 690.08,283.42 681.49,281.29 672.80,279.68 664.02,278.60 655.19,278.05 646.34,278.02 637.52,278.52 633.00,279.05"/>
    </edge>
    <edge id="1422" from="1370" to="1421" priority="-1" shape="619.70,279.54 605.06,273.17 590.07,267.66 574.79,263.01 559.28,259.26 543.57,256.39 527.72,254.44 511.79,253.40 495.82,253.28 479.87,254.07 464.00,255.78 448.24,258.40 432.67,261.92">
        <lane id="1422_0" index="0" speed="13.89" length="174.24" shape="604.38,274.62 589.56,269.18 574.37,264.55 558.95,260.83 543.33,257.97 527.57,256.03 511.73,255.00 495.85,254.88 480.00,255.67 464.22,257.37 448.55,259.97 433.36,263.41"/>
    </edge>
    <edge id="146" from="16" to="145" priority="-1" shape="1189.50,615.53 1175.66,602.33 1160.31,590.93 1143.67,581.51 1126.00,574.20 1107.56,569.12 1088.64,566.34 1069.52,565.90 1050.49,567.83 1031.85,572.07 1013.86,578.57 996.81,587.24 980.96,597.93">
        <lane id="146_0" index="0" speed="13.89" length="204.68" shape="1180.17,608.84 1174.63,603.56 1159.44,592.27 1142.97,582.95 1125.48,575.72 1107.23,570.69 1088.50,567.94 1069.58,567.50 1050.75,569.41 1032.30,573.61 1014.50,580.04 997.62,588.62 991.19,592.96"/>
    </edge>
    <edge id="1532" from="844" to="1531" priority="-1" shape="264.18,938.12 256.86,940.78 249.83,944.12 243.16,948.14 236.90,952.77 231.12,957.99 225.88,963.75 221.21,969.98 217.17,976.64 213.78,983.65 211.10,990.96 209.12,998.49 207.89,1006.18">
        <lane id="1532_0" index="0" speed="13.89" length="91.61" shape="264.61,939.67 257.48,942.26 250.59,945.53 244.05,949.47 237.91,954.01 232.25,959.12 227.11,964.77 222.54,970.88 218.58,977.40 215.25,984.28 212.63,991.44 210.69,998.82 209.47,1006.43"/>
    </edge>
    <edge id="1534" from="1131" to="804" priority="-1" shape="577.60,804.68 567.15,806.16 556.79,808.24 546.57,810.89 536.52,814.12 526.67,817.92 517.05,822.27 507.69,827.16 498.63,832.57 489.88,838.49 481.48,844.89 473.47,851.76 465.85,859.07">
        <lane id="1534_0" index="0" speed="13.89" length="95.45" shape="559.02,809.42 557.15,809.80 547.02,812.43 537.05,815.63 527.29,819.40 517.75,823.71 508.47,828.56 499.49,833.92 490.81,839.79 482.49,846.13 475.05,852.51"/>
    </edge>
    <edge id="154" from="121" to="153" priority="-1" shape="1328.13,478.77 1310.82,472.13 1293.92,464.52 1277.47,455.97 1261.53,446.50 1246.15,436.15 1231.37,424.95 1217.26,412.93 1203.85,400.13 1191.18,386.60 1179.29,372.37 1168.23,357.49 1158.03,342.01">
        <lane id="154_0" index="0" speed="13.89" length="197.32" shape="1315.29,475.56 1310.20,473.61 1293.22,465.96 1276.69,457.37 1260.67,447.85 1245.22,437.45 1230.37,426.20 1216.19,414.12 1202.71,401.26 1189.98,387.66 1178.03,373.36 1166.92,358.41 1163.85,353.75"/>
    </edge>
    <edge id="1552" from="1131" to="1551" priority="-1" shape="577.60,804.68 562.68,795.79 548.47,785.80 535.04,774.78 522.49,762.77 510.87,749.86 500.26,736.11 490.70,721.60 482.27,706.42 475.00,690.64 468.93,674.37 464.11,657.68 460.55,640.68">
        <lane id="1552_0" index="0" speed="13.89" length="190.69" shape="560.46,796.19 547.50,787.07 533.98,775.98 521.34,763.88 509.64,750.89 498.96,737.04 489.33,722.43 480.84,707.14 473.52,691.26 467.41,674.87 462.56,658.07 458.98,641.01"/>
    </edge>
    <edge id="1556" from="1381" to="1555" priority="-1" shape="1428.66,822.22 1424.56,810.51 1421.57,798.47 1419.73,786.21 1419.04,773.82 1419.53,761.43 1421.17,749.13 1423.96,737.04 1427.88,725.27 1432.88,713.92 1438.92,703.09 1445.96,692.87 1453.92,683.36">
        <lane id="1556_0" index="0" speed="13.89" length="139.34" shape="1423.46,812.20 1423.03,810.97 1420.00,798.78 1418.14,786.37 1417.44,773.83 1417.93,761.29 1419.59,748.84 1422.42,736.61 1426.39,724.69 1431.45,713.21 1437.56,702.24 1444.68,691.90 1452.69,682.33"/>
    </edge>
    <edge id="1560" from="1381" to="1559" priority="-1" shape="1428.66,822.22 1444.46,831.51 1461.06,839.26 1478.34,845.39 1496.11,849.84 1514.23,852.58 1532.53,853.58 1550.85,852.84 1569.00,850.34 1586.84,846.14 1604.19,840.24 1620.91,832.73 1636.83,823.65">
        <lane id="1560_0" index="0" speed="13.89" length="199.39" shape="1445.75,830.35 1461.67,837.78 1478.80,843.86 1496.42,848.27 1514.39,850.99 1532.54,851.98 1550.71,851.24 1568.71,848.77 1586.40,844.60 1603.60,838.75 1620.18,831.30 1636.04,822.26"/>
    </edge>
    <edge id="158" from="121" to="157" priority="-1" shape="1328.13,478.77 1336.61,483.08 1344.81,487.90 1352.70,493.20 1360.25,498.98 1367.44,505.21 1374.24,511.86 1380.62,518.91 1386.55,526.34 1392.03,534.12 1397.02,542.21 1401.51,550.60 1405.48,559.24">
        <lane id="158_0" index="0" speed="13.89" length="93.70" shape="1344.27,485.73 1345.66,486.55 1353.63,491.90 1361.26,497.74 1368.52,504.03 1375.39,510.75 1381.84,517.87 1387.83,525.38 1393.37,533.24 1398.41,541.41 1402.94,549.89 1405.29,554.99"/>
    </edge>
    <edge id="1594" from="210" to="1593" priority="-1" shape="1100.99,443.69 1093.64,446.83 1086.57,450.57 1079.83,454.86 1073.46,459.69 1067.51,465.02 1062.01,470.82 1057.00,477.05 1052.51,483.66 1048.57,490.62 1045.22,497.87 1042.46,505.38 1040.33,513.08">
        <lane id="1594_0" index="0" speed="13.89" length="63.65" shape="1075.03,460.51 1074.48,460.93 1068.63,466.17 1063.22,471.87 1058.29,478.00 1053.87,484.51 1049.99,491.35 1046.70,498.48 1043.98,505.87 1041.87,513.51"/>
    </edge>
    <edge id="1598" from="1396" to="1597" priority="-1" shape="420.76,586.31 425.51,604.16 428.53,622.39 429.80,640.82 429.30,659.29 427.03,677.62 423.02,695.66 417.31,713.23 409.94,730.17 400.99,746.33 390.53,761.56 378.67,775.72 365.50,788.68">
        <lane id="1598_0" index="0" speed="13.89" length="207.71" shape="425.65,598.45 427.08,603.82 430.12,622.20 431.40,640.79 430.90,659.41 428.61,677.89 424.57,696.08 418.81,713.80 411.38,730.88 402.35,747.17 391.81,762.53 379.85,776.81 368.54,787.94"/>
    </edge>
    <edge id="1604" from="1396" to="1603" priority="-1" shape="420.76,586.31 406.24,579.01 392.43,570.42 379.47,560.61 367.44,549.67 356.46,537.68 346.60,524.75 337.96,510.98 330.61,496.49 324.59,481.38 319.97,465.80 316.78,449.85 315.05,433.69">
        <lane id="1604_0" index="0" speed="13.89" length="174.14" shape="409.97,582.67 405.46,580.41 391.52,571.74 378.45,561.84 366.31,550.80 355.23,538.71 345.28,525.66 336.57,511.77 329.15,497.15 323.08,481.90 318.42,466.19 315.20,450.09 314.66,445.06"/>
    </edge>
    <edge id="17" from="1" to="16" priority="-1" shape="1114.07,830.37 1130.69,818.46 1145.89,804.78 1159.48,789.50 1171.29,772.81 1181.17,754.91 1189.01,736.02 1194.70,716.38 1198.18,696.23 1199.40,675.82 1198.34,655.39 1195.03,635.22 1189.50,615.53">
        <lane id="17_0" index="0" speed="13.89" length="219.61" shape="1122.38,822.45 1129.69,817.21 1144.75,803.65 1158.23,788.50 1169.93,771.96 1179.73,754.21 1187.50,735.49 1193.14,716.02 1196.59,696.05 1197.80,675.81 1196.75,655.56 1193.47,635.57 1191.32,627.94"/>
    </edge>
    <edge id="1710" from="1421" to="1603" priority="-1" shape="432.67,261.92 416.01,269.66 400.19,278.99 385.35,289.80 371.62,302.01 359.15,315.50 348.05,330.13 338.42,345.77 330.36,362.28 323.94,379.48 319.22,397.24 316.25,415.36 315.05,433.69">
        <lane id="1710_0" index="0" speed="13.89" length="201.94" shape="433.03,263.51 416.76,271.08 401.07,280.33 386.36,291.05 372.74,303.15 360.38,316.53 349.37,331.04 339.82,346.54 331.83,362.91 325.47,379.97 320.79,397.58 317.84,415.54 317.72,417.42"/>
    </edge>
    <edge id="178" from="121" to="177" priority="-1" shape="1328.13,478.77 1342.03,473.99 1355.50,468.11 1368.46,461.16 1380.81,453.19 1392.48,444.24 1403.39,434.39 1413.47,423.70 1422.66,412.22 1430.89,400.04 1438.11,387.24 1444.28,373.90 1449.36,360.10">
        <lane id="178_0" index="0" speed="13.89" length="156.62" shape="1344.12,471.33 1354.80,466.67 1367.65,459.78 1379.89,451.88 1391.46,443.01 1402.27,433.25 1412.26,422.65 1421.37,411.27 1429.53,399.20 1436.68,386.51 1442.80,373.29 1447.58,360.31"/>
    </edge>
    <edge id="180" from="145" to="179" priority="-1" shape="980.96,597.93 960.12,594.63 939.78,589.01 920.20,581.14 901.63,571.13 884.29,559.09 868.42,545.19 854.21,529.60 841.83,512.51 831.45,494.13 823.20,474.71 817.18,454.49 813.46,433.72">
        <lane id="180_0" index="0" speed="13.89" length="208.03" shape="948.55,593.09 939.27,590.53 919.52,582.59 900.79,572.50 883.30,560.35 867.30,546.33 852.97,530.61 840.48,513.38 830.01,494.84 821.69,475.25 815.62,454.86 814.41,448.10"/>
    </edge>
    <edge id="1830" from="192" to="1829" priority="-1" shape="1127.94,238.28 1146.98,237.28 1165.93,235.14 1184.71,231.90 1203.28,227.54 1221.55,222.09 1239.46,215.57 1256.96,208.00 1273.98,199.41 1290.46,189.83 1306.35,179.28 1321.58,167.82 1336.11,155.47">
        <lane id="1830_0" index="0" speed="13.89" length="203.19" shape="1139.67,236.06 1146.85,235.68 1165.70,233.56 1184.39,230.33 1202.87,225.99 1221.05,220.57 1238.87,214.08 1256.28,206.55 1273.22,198.00 1289.61,188.47 1305.43,177.97 1320.58,166.57 1325.38,162.49"/>
    </edge>
    <edge id="1832" from="192" to="1831" priority="-1" shape="1127.94,238.28 1117.14,236.46 1106.56,233.64 1096.28,229.85 1086.40,225.13 1077.00,219.51 1068.16,213.04 1059.95,205.79 1052.46,197.80 1045.74,189.15 1039.85,179.91 1034.84,170.17 1030.76,160.01">
        <lane id="1832_0" index="0" speed="13.89" length="121.22" shape="1116.01,237.82 1106.08,235.17 1095.66,231.33 1085.64,226.54 1076.12,220.85 1067.16,214.29 1058.83,206.94 1051.24,198.84 1044.43,190.07 1038.46,180.71 1033.38,170.84 1029.28,160.61"/>
    </edge>
    <edge id="188" from="145" to="187" priority="-1" shape="980.96,597.93 963.77,599.45 946.84,602.82 930.38,607.98 914.56,614.89 899.58,623.46 885.61,633.59 872.81,645.16 861.33,658.04 851.30,672.08 842.83,687.12 836.04,702.99 830.99,719.49">
        <lane id="188_0" index="0" speed="13.89" length="158.11" shape="948.56,604.11 947.24,604.37 930.94,609.48 915.28,616.32 900.45,624.81 886.62,634.83 873.95,646.29 862.58,659.04 852.65,672.94 844.27,687.83 837.54,703.54 836.67,706.41"/>
    </edge>
    <edge id="190" from="4" to="187" priority="-1" shape="989.78,881.03 970.37,876.09 951.55,869.25 933.49,860.59 916.38,850.18 900.39,838.14 885.66,824.57 872.34,809.61 860.57,793.41 850.46,776.12 842.11,757.92 835.60,738.98 830.99,719.49">
        <lane id="190_0" index="0" speed="13.89" length="211.52" shape="976.04,879.18 969.90,877.62 950.93,870.73 932.73,862.00 915.48,851.51 899.36,839.37 884.52,825.69 871.09,810.61 859.23,794.29 849.04,776.86 840.62,758.52 834.06,739.43 833.29,736.18"/>
    </edge>
    <edge id="193" from="153" to="192" priority="-1" shape="1158.03,342.01 1152.65,334.53 1147.75,326.74 1143.34,318.65 1139.43,310.31 1136.06,301.74 1133.22,292.98 1130.93,284.06 1129.19,275.01 1128.03,265.88 1127.43,256.68 1127.40,247.47 1127.94,238.28">
        <lane id="193_0" index="0" speed="13.89" length="86.22" shape="1149.04,331.80 1146.37,327.55 1141.91,319.37 1137.96,310.94 1134.55,302.28 1131.68,293.43 1129.37,284.41 1127.61,275.26 1126.44,266.03 1125.83,256.73 1125.81,250.01"/>
    </edge>
    <edge id="1935" from="177" to="1829" priority="-1" shape="1449.36,360.10 1446.48,340.31 1442.32,320.75 1436.87,301.50 1430.18,282.66 1422.26,264.29 1413.16,246.48 1402.90,229.31 1391.54,212.85 1379.13,197.17 1365.71,182.34 1351.35,168.42 1336.11,155.47">
        <lane id="1935_0" index="0" speed="13.89" length="224.09" shape="1447.66,359.53 1444.90,340.59 1440.77,321.13 1435.34,301.99 1428.69,283.25 1420.81,264.97 1411.76,247.26 1401.55,230.18 1390.25,213.80 1377.91,198.20 1364.56,183.45 1350.27,169.61 1345.69,165.71"/>
    </edge>
    <edge id="1937" from="1597" to="804" priority="-1" shape="365.50,788.68 371.44,797.30 377.93,805.53 384.94,813.31 392.43,820.63 400.38,827.44 408.76,833.73 417.52,839.47 426.64,844.62 436.07,849.18 445.78,853.12 455.72,856.42 465.85,859.07">
        <lane id="1937_0" index="0" speed="13.89" length="111.60" shape="368.34,789.98 372.73,796.35 379.15,804.50 386.09,812.20 393.51,819.45 401.38,826.19 409.68,832.42 418.35,838.10 427.38,843.20 436.72,847.72 446.33,851.62 456.18,854.89 456.33,854.93"/>
    </edge>
    <edge id="1948" from="1603" to="1947" priority="-1" shape="315.05,433.69 303.68,423.91 291.51,415.14 278.64,407.43 265.17,400.85 251.18,395.43 236.78,391.23 222.08,388.27 207.18,386.56 192.19,386.13 177.21,386.98 162.36,389.10 147.75,392.47">
        <lane id="1948_0" index="0" speed="13.89" length="146.96" shape="301.49,424.30 290.63,416.48 277.88,408.84 264.53,402.32 250.67,396.95 236.40,392.79 221.83,389.85 207.07,388.16 192.21,387.73 177.37,388.57 162.84,390.65"/>
    </edge>
    <edge id="2069" from="598" to="2068" priority="-1" shape="836.43,1060.05 843.18,1075.92 851.63,1090.95 861.69,1104.96 873.23,1117.78 886.11,1129.25 900.17,1139.23 915.25,1147.60 931.15,1154.27 947.69,1159.14 964.67,1162.16 981.88,1163.30 999.11,1162.53">
        <lane id="2069_0" index="0" speed="13.89" length="178.81" shape="842.28,1069.72 844.62,1075.21 852.98,1090.09 862.94,1103.96 874.36,1116.64 887.11,1128.00 901.02,1137.87 915.95,1146.16 931.69,1152.76 948.06,1157.58 964.86,1160.57 981.90,1161.70 984.05,1161.60"/>
    </edge>
    <edge id="2073" from="1829" to="2072" priority="-1" shape="1336.11,155.47 1342.69,150.35 1348.85,144.73 1354.55,138.65 1359.75,132.13 1364.41,125.22 1368.52,117.96 1372.04,110.40 1374.96,102.59 1377.24,94.57 1378.89,86.40 1379.89,78.12 1380.23,69.79">
        <lane id="2073_0" index="0" speed="13.89" length="84.73" shape="1345.84,145.31 1347.73,143.59 1353.34,137.60 1358.46,131.18 1363.05,124.38 1367.10,117.23 1370.56,109.78 1373.44,102.09 1375.68,94.19 1377.31,86.15 1378.29,77.99 1378.63,69.72"/>
    </edge>
    <edge id="211" from="153" to="210" priority="-1" shape="1158.03,342.01 1149.10,347.13 1140.71,353.10 1132.95,359.86 1125.89,367.35 1119.59,375.50 1114.12,384.22 1109.53,393.43 1105.86,403.05 1103.16,412.98 1101.43,423.13 1100.71,433.40 1100.99,443.69">
        <lane id="211_0" index="0" speed="13.89" length="95.53" shape="1147.25,350.41 1141.70,354.36 1134.06,361.01 1127.11,368.39 1120.90,376.42 1115.52,385.00 1111.00,394.07 1107.38,403.55 1104.72,413.33 1103.02,423.32 1102.49,430.93"/>
    </edge>
    <edge id="2182" from="1947" to="2181" priority="-1" shape="147.75,392.47 139.76,376.66 130.85,361.35 121.08,346.57 110.46,332.39 99.03,318.86 86.83,306.01 73.91,293.89 60.30,282.55 46.06,272.02 31.23,262.33 15.86,253.53 0.00,245.63">
        <lane id="2182_0" index="0" speed="13.89" length="192.23" shape="137.52,376.00 129.49,362.19 119.77,347.49 109.21,333.39 97.84,319.93 85.70,307.15 72.85,295.09 59.31,283.81 45.15,273.33 30.39,263.70 15.11,254.94 -0.71,247.06"/>
    </edge>
    <edge id="2186" from="1947" to="2185" priority="-1" shape="147.75,392.47 160.12,407.79 170.52,424.51 178.78,442.39 184.79,461.14 188.46,480.48 189.72,500.13 188.56,519.79 185.00,539.16 179.09,557.94 170.92,575.85 160.62,592.63 148.33,608.02">
        <lane id="2186_0" index="0" speed="13.89" length="223.34" shape="158.49,403.22 161.43,406.86 171.93,423.75 180.27,441.81 186.34,460.75 190.05,480.28 191.32,500.13 190.15,519.98 186.56,539.55 180.59,558.51 172.33,576.60 161.93,593.55 149.58,609.02"/>
    </edge>
    <edge id="221" from="179" to="220" priority="-1" shape="813.46,433.72 825.66,435.18 837.94,435.34 850.17,434.21 862.21,431.80 873.93,428.13 885.20,423.26 895.90,417.22 905.90,410.09 915.10,401.95 923.39,392.88 930.67,383.00 936.88,372.40">
        <lane id="221_0" index="0" speed="13.89" length="115.96" shape="827.89,433.61 837.88,433.74 849.94,432.62 861.81,430.25 873.37,426.63 884.49,421.82 895.04,415.87 904.90,408.84 913.98,400.81 922.15,391.86 927.52,384.57"/>
    </edge>
    <edge id="2232" from="1947" to="2231" priority="-1" shape="147.75,392.47 149.49,383.55 151.74,374.74 154.49,366.07 157.74,357.58 161.47,349.29 165.67,341.23 170.33,333.42 175.43,325.90 180.95,318.68 186.89,311.79 193.21,305.25 199.89,299.09">
        <lane id="2232_0" index="0" speed="13.89" length="90.78" shape="150.50,373.34 152.98,365.54 156.26,356.97 160.03,348.59 164.27,340.45 168.98,332.56 174.13,324.96 179.71,317.67 185.71,310.71 192.09,304.11 198.81,297.91"/>
    </edge>
    <edge id="2241" from="766" to="2240" priority="-1" shape="632.91,1175.01 646.50,1178.11 659.70,1182.58 672.39,1188.36 684.42,1195.40 695.67,1203.63 706.02,1212.96 715.38,1223.30 723.63,1234.53 730.70,1246.54 736.51,1259.21 741.01,1272.41 744.14,1285.99">
        <lane id="2241_0" index="0" speed="13.89" length="153.45" shape="648.44,1177.08 660.29,1181.09 673.13,1186.94 685.30,1194.06 696.68,1202.39 707.15,1211.83 716.62,1222.29 724.97,1233.65 732.12,1245.80 738.00,1258.62 742.55,1271.97 745.70,1285.63"/>
    </edge>
    <edge id="2253" from="766" to="2252" priority="-1" shape="632.91,1175.01 627.05,1190.43 620.05,1205.38 611.95,1219.75 602.80,1233.48 592.65,1246.49 581.55,1258.71 569.58,1270.06 556.78,1280.48 543.25,1289.92 529.05,1298.32 514.26,1305.63 498.96,1311.82">
        <lane id="2253_0" index="0" speed="13.89" length="184.47" shape="629.13,1189.46 628.52,1191.05 621.47,1206.11 613.31,1220.59 604.10,1234.42 593.87,1247.52 582.69,1259.83 570.64,1271.26 557.74,1281.76 544.12,1291.27 529.81,1299.73 514.92,1307.09 499.56,1313.30"/>
    </edge>
    <edge id="2271" from="2068" to="2270" priority="-1" shape="999.11,1162.53 1018.45,1170.11 1038.55,1175.34 1059.12,1178.14 1079.89,1178.49 1100.55,1176.37 1120.81,1171.81 1140.39,1164.88 1159.00,1155.67 1176.39,1144.32 1192.31,1130.98 1206.54,1115.85 1218.87,1099.14">
        <lane id="2271_0" index="0" speed="13.89" length="233.97" shape="1011.94,1165.84 1018.95,1168.59 1038.86,1173.77 1059.24,1176.54 1079.82,1176.89 1100.29,1174.79 1120.37,1170.27 1139.77,1163.40 1158.21,1154.28 1175.44,1143.03 1191.21,1129.81 1205.31,1114.82 1217.58,1098.19"/>
    </edge>
    <edge id="2277" from="2068" to="2276" priority="-1" shape="999.11,1162.53 994.17,1174.60 989.90,1186.93 986.31,1199.47 983.41,1212.19 981.20,1225.05 979.71,1238.01 978.92,1251.03 978.84,1264.07 979.48,1277.10 980.83,1290.08 982.88,1302.96 985.64,1315.71">
        <lane id="2277_0" index="0" speed="13.89" length="140.57" shape="995.01,1177.06 991.43,1187.41 987.86,1199.87 984.98,1212.50 982.78,1225.28 981.30,1238.15 980.52,1251.08 980.44,1264.04 981.08,1276.98 982.42,1289.87 984.45,1302.66 987.20,1315.37"/>
    </edge>
    <edge id="231" from="179" to="230" priority="-1" shape="813.46,433.72 802.74,435.83 792.22,438.79 781.97,442.59 772.06,447.19 762.55,452.57 753.50,458.70 744.97,465.53 737.01,473.02 729.68,481.13 723.03,489.80 717.09,498.97 711.90,508.59">
        <lane id="231_0" index="0" speed="13.89" length="115.64" shape="800.81,438.04 792.72,440.31 782.59,444.07 772.79,448.61 763.39,453.93 754.45,459.99 746.02,466.74 738.15,474.14 730.91,482.15 724.34,490.72 718.47,499.79 713.70,508.61"/>
    </edge>
    <edge id="232" from="187" to="230" priority="-1" shape="830.99,719.49 813.01,708.25 796.12,695.43 780.46,681.13 766.16,665.48 753.33,648.60 742.08,630.62 732.50,611.71 724.67,592.00 718.65,571.67 714.50,550.87 712.24,529.79 711.90,508.59">
        <lane id="232_0" index="0" speed="13.89" length="241.04" shape="818.13,713.34 812.10,709.57 795.09,696.66 779.33,682.26 764.93,666.51 752.01,649.51 740.69,631.41 731.04,612.37 723.16,592.52 717.10,572.05 712.92,551.11 710.64,529.89 710.31,509.45"/>
    </edge>
    <edge id="234" from="187" to="233" priority="-1" shape="830.99,719.49 825.53,726.66 819.30,733.19 812.40,738.99 804.89,744.00 796.89,748.14 788.47,751.38 779.75,753.66 770.82,754.98 761.81,755.30 752.82,754.62 743.96,752.95 735.33,750.32">
        <lane id="234_0" index="0" speed="13.89" length="78.07" shape="821.46,733.25 820.40,734.36 813.36,740.27 805.70,745.38 797.55,749.60 788.96,752.91 780.07,755.23 770.97,756.58 761.78,756.90 752.61,756.21 749.69,755.66"/>
    </edge>
    <edge id="238" from="210" to="220" priority="-1" shape="1100.99,443.69 1085.26,446.66 1069.30,447.91 1053.30,447.42 1037.44,445.20 1021.92,441.29 1006.92,435.71 992.60,428.55 979.14,419.88 966.70,409.80 955.43,398.44 945.45,385.92 936.88,372.40">
        <lane id="238_0" index="0" speed="13.89" length="148.10" shape="1070.94,449.39 1069.34,449.51 1053.16,449.02 1037.13,446.77 1021.44,442.82 1006.28,437.18 991.81,429.94 978.20,421.18 965.63,410.99 954.23,399.51 944.14,386.85 943.69,386.14"/>
    </edge>
    <edge id="264" from="2" to="263" priority="-1" shape="1127.27,922.40 1136.76,925.52 1146.48,927.85 1156.36,929.36 1166.33,930.05 1176.32,929.92 1186.26,928.95 1196.09,927.17 1205.75,924.58 1215.15,921.20 1224.24,917.05 1232.96,912.17 1241.24,906.58">
        <lane id="264_0" index="0" speed="13.89" length="89.34" shape="1138.00,924.17 1146.79,926.28 1156.54,927.77 1166.37,928.45 1176.23,928.32 1186.04,927.36 1195.74,925.61 1205.27,923.05 1214.55,919.72 1223.52,915.62 1224.75,914.93"/>
    </edge>
    <edge id="275" from="263" to="274" priority="-1" shape="1241.24,906.58 1237.99,919.51 1235.51,932.61 1233.80,945.84 1232.89,959.14 1232.76,972.47 1233.41,985.79 1234.86,999.04 1237.08,1012.19 1240.08,1025.18 1243.84,1037.97 1248.35,1050.52 1253.60,1062.78">
        <lane id="275_0" index="0" speed="13.89" length="140.60" shape="1238.61,924.85 1237.09,932.86 1235.39,946.00 1234.49,959.20 1234.36,972.44 1235.01,985.66 1236.45,998.82 1238.65,1011.88 1241.63,1024.77 1245.36,1037.47 1249.84,1049.93 1255.07,1062.15"/>
    </edge>
    <edge id="295" from="263" to="294" priority="-1" shape="1241.24,906.58 1255.96,914.36 1271.28,920.89 1287.10,926.11 1303.29,929.99 1319.75,932.51 1336.37,933.64 1353.02,933.38 1369.59,931.73 1385.96,928.70 1402.03,924.31 1417.67,918.59 1432.78,911.59">
        <lane id="295_0" index="0" speed="13.89" length="182.44" shape="1254.74,911.91 1256.65,912.91 1271.85,919.39 1287.54,924.57 1303.60,928.42 1319.93,930.92 1336.41,932.04 1352.93,931.78 1369.36,930.14 1385.60,927.14 1401.54,922.78 1417.06,917.11 1430.75,910.77"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1" shape="1114.07,830.37 1109.95,837.73 1106.72,845.53 1104.45,853.66 1103.15,862.00 1102.85,870.43 1103.55,878.84 1105.24,887.11 1107.90,895.12 1111.49,902.75 1115.96,909.91 1121.24,916.49 1127.27,922.40">
        <lane id="3_0" index="0" speed="13.89" length="66.17" shape="1109.06,844.07 1108.24,846.05 1106.02,854.00 1104.75,862.15 1104.45,870.39 1105.14,878.61 1106.79,886.70 1109.39,894.53 1112.90,901.98 1116.23,907.32"/>
    </edge>
    <edge id="327" from="263" to="326" priority="-1" shape="1241.24,906.58 1255.18,893.17 1267.45,878.22 1277.88,861.93 1286.34,844.54 1292.70,826.27 1296.88,807.39 1298.82,788.14 1298.50,768.80 1295.91,749.63 1291.09,730.90 1284.12,712.86 1275.08,695.76">
        <lane id="327_0" index="0" speed="13.89" length="214.51" shape="1250.53,895.43 1254.00,892.08 1266.15,877.28 1276.48,861.15 1284.86,843.92 1291.16,825.83 1295.30,807.14 1297.22,788.07 1296.90,768.92 1294.34,749.94 1289.56,731.39 1282.66,713.52 1274.18,697.49"/>
    </edge>
    <edge id="440" from="326" to="157" priority="-1" shape="1275.08,695.76 1278.08,679.19 1282.81,663.03 1289.23,647.46 1297.26,632.66 1306.82,618.79 1317.79,606.01 1330.05,594.47 1343.46,584.29 1357.88,575.59 1373.14,568.46 1389.06,562.99 1405.48,559.24">
        <lane id="440_0" index="0" speed="13.89" length="198.90" shape="1273.70,694.39 1276.52,678.82 1281.30,662.50 1287.78,646.77 1295.89,631.82 1305.55,617.81 1316.63,604.90 1329.02,593.25 1342.56,582.96 1357.13,574.18 1372.54,566.97 1388.62,561.45 1401.28,558.56"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1" shape="1114.07,830.37 1102.33,828.15 1090.43,827.16 1078.49,827.42 1066.63,828.92 1055.00,831.65 1043.72,835.57 1032.91,840.65 1022.69,846.83 1013.16,854.04 1004.44,862.21 996.62,871.24 989.78,881.03">
        <lane id="5_0" index="0" speed="13.89" length="114.85" shape="1099.54,829.52 1090.38,828.76 1078.61,829.02 1066.91,830.50 1055.45,833.19 1044.32,837.05 1033.67,842.06 1023.59,848.16 1014.19,855.27 1005.59,863.32 998.12,871.96"/>
    </edge>
    <edge id="569" from="2" to="568" priority="-1" shape="1127.27,922.40 1106.16,921.14 1085.06,922.50 1064.29,926.46 1044.17,932.95 1025.01,941.89 1007.09,953.12 990.71,966.48 976.09,981.76 963.48,998.73 953.07,1017.13 945.00,1036.68 939.42,1057.07">
        <lane id="569_0" index="0" speed="13.89" length="232.98" shape="1108.65,922.89 1106.16,922.74 1085.26,924.09 1064.69,928.01 1044.76,934.44 1025.78,943.30 1008.02,954.42 991.80,967.66 977.31,982.79 964.82,999.60 954.51,1017.83 946.52,1037.20 940.96,1057.49"/>
    </edge>
    <edge id="577" from="220" to="576" priority="-1" shape="936.88,372.40 922.53,360.85 908.89,348.48 896.01,335.31 883.94,321.41 872.71,306.81 862.36,291.57 852.94,275.75 844.47,259.39 836.99,242.57 830.51,225.32 825.08,207.73 820.69,189.84">
        <lane id="577_0" index="0" speed="13.89" length="188.61" shape="925.94,365.65 921.49,362.07 907.78,349.63 894.83,336.39 882.70,322.42 871.41,307.75 861.01,292.43 851.54,276.53 843.03,260.08 835.51,243.18 829.00,225.84 824.19,210.27"/>
    </edge>
    <edge id="580" from="233" to="579" priority="-1" shape="735.33,750.32 738.91,768.60 741.18,787.09 742.14,805.70 741.78,824.33 740.11,842.88 737.13,861.27 732.85,879.40 727.30,897.19 720.51,914.54 712.50,931.36 703.33,947.57 693.03,963.10">
        <lane id="580_0" index="0" speed="13.89" length="196.44" shape="739.85,765.06 740.49,768.35 742.77,786.95 743.74,805.67 743.38,824.42 741.70,843.08 738.70,861.58 734.39,879.82 728.81,897.72 721.98,915.18 713.92,932.10 704.69,948.41 701.57,953.11"/>
    </edge>
    <edge id="599" from="4" to="598" priority="-1" shape="989.78,881.03 981.77,899.34 972.79,917.20 962.86,934.54 952.01,951.33 940.28,967.51 927.69,983.03 914.28,997.85 900.10,1011.93 885.17,1025.23 869.56,1037.71 853.30,1049.32 836.43,1060.05">
        <lane id="599_0" index="0" speed="13.89" length="215.83" shape="985.73,894.29 983.22,900.02 974.20,917.96 964.23,935.37 953.33,952.23 941.55,968.48 928.91,984.07 915.44,998.96 901.20,1013.10 886.20,1026.45 870.53,1038.99 854.19,1050.65 846.73,1055.39"/>
    </edge>
    <edge id="610" from="576" to="609" priority="-1" shape="820.69,189.84 816.55,201.48 811.58,212.80 805.79,223.71 799.21,234.18 791.90,244.13 783.87,253.53 775.17,262.31 765.86,270.43 755.98,277.86 745.59,284.54 734.73,290.44 723.47,295.53">
        <lane id="610_0" index="0" speed="13.89" length="117.34" shape="814.72,209.64 813.02,213.50 807.18,224.51 800.53,235.08 793.15,245.12 785.05,254.61 776.27,263.48 766.87,271.67 756.89,279.17 746.41,285.92 735.44,291.87 734.66,292.23"/>
    </edge>
    <edge id="612" from="576" to="611" priority="-1" shape="820.69,189.84 822.52,171.89 825.50,154.08 829.61,136.51 834.84,119.24 841.17,102.34 848.57,85.88 857.01,69.92 866.46,54.55 876.87,39.81 888.20,25.76 900.42,12.48 913.46,0.00">
        <lane id="612_0" index="0" speed="13.89" length="191.27" shape="822.31,163.45 823.93,153.77 828.06,136.10 833.32,118.73 839.69,101.73 847.13,85.18 855.62,69.13 865.12,53.67 875.59,38.85 886.99,24.72 899.28,11.36 912.35,-1.16"/>
    </edge>
    <edge id="654" from="576" to="653" priority="-1" shape="820.69,189.84 817.45,177.68 813.02,165.89 807.45,154.60 800.79,143.92 793.10,133.95 784.47,124.79 774.97,116.53 764.70,109.25 753.77,103.02 742.26,97.90 730.31,93.94 718.03,91.19">
        <lane id="654_0" index="0" speed="13.89" length="121.72" shape="810.85,165.11 806.05,155.38 799.47,144.83 791.88,134.99 783.36,125.95 773.98,117.79 763.84,110.60 753.05,104.45 741.68,99.39 729.88,95.48 718.73,92.99"/>
    </edge>
    <edge id="757" from="579" to="598" priority="-1" shape="693.03,963.10 697.66,978.24 704.11,992.69 712.30,1006.23 722.09,1018.66 733.35,1029.79 745.89,1039.45 759.52,1047.49 774.04,1053.78 789.23,1058.24 804.85,1060.79 820.66,1061.40 836.43,1060.05">
        <lane id="757_0" index="0" speed="13.89" length="133.78" shape="711.64,1002.05 713.62,1005.32 723.29,1017.59 734.40,1028.58 746.79,1038.12 760.25,1046.06 774.59,1052.27 789.59,1056.68 805.01,1059.19 820.62,1059.80 825.54,1059.38"/>
    </edge>
    <edge id="767" from="579" to="766" priority="-1" shape="693.03,963.10 696.97,981.92 699.24,1001.01 699.84,1020.23 698.74,1039.42 695.97,1058.45 691.53,1077.16 685.48,1095.41 677.85,1113.06 668.70,1129.97 658.11,1146.01 646.14,1161.06 632.91,1175.01">
        <lane id="767_0" index="0" speed="13.89" length="173.63" shape="700.97,1005.25 701.44,1020.25 700.33,1039.58 697.54,1058.75 693.07,1077.60 686.98,1095.98 679.29,1113.76 670.07,1130.79 659.41,1146.95 647.35,1162.11 644.82,1164.78"/>
    </edge>
    <edge id="779" from="579" to="778" priority="-1" shape="693.03,963.10 677.92,954.14 662.12,946.47 645.73,940.14 628.87,935.20 611.66,931.68 594.22,929.61 576.66,929.00 559.11,929.85 541.70,932.16 524.54,935.91 507.75,941.08 491.45,947.63">
        <lane id="779_0" index="0" speed="13.89" length="181.37" shape="681.00,957.82 677.16,955.55 661.48,947.94 645.22,941.66 628.48,936.75 611.40,933.26 594.10,931.21 576.67,930.60 559.25,931.44 541.98,933.74 524.95,937.46 508.28,942.59 505.89,943.55"/>
    </edge>
    <edge id="794" from="609" to="793" priority="-1" shape="723.47,295.53 715.01,307.90 707.32,320.76 700.43,334.07 694.35,347.77 689.13,361.82 684.77,376.16 681.29,390.73 678.71,405.50 677.03,420.39 676.25,435.35 676.40,450.34 677.45,465.29">
        <lane id="794_0" index="0" speed="13.89" length="140.58" shape="717.11,307.66 716.36,308.76 708.72,321.54 701.87,334.76 695.83,348.37 690.65,362.33 686.31,376.58 682.86,391.05 680.29,405.73 678.63,420.52 677.85,435.38 677.90,440.63"/>
    </edge>
    <edge id="805" from="778" to="804" priority="-1" shape="491.45,947.63 491.73,939.80 491.56,931.96 490.94,924.15 489.87,916.39 488.35,908.70 486.40,901.11 484.00,893.65 481.18,886.34 477.95,879.20 474.31,872.26 470.27,865.54 465.85,859.07">
        <lane id="805_0" index="0" speed="13.89" length="66.92" shape="489.97,932.66 489.96,932.04 489.35,924.32 488.29,916.65 486.79,909.05 484.86,901.55 482.49,894.18 479.70,886.96 476.51,879.90 472.91,873.04 470.67,869.31"/>
    </edge>
    <edge id="813" from="778" to="812" priority="-1" shape="491.45,947.63 495.81,959.60 498.63,972.03 499.88,984.71 499.52,997.45 497.57,1010.04 494.05,1022.29 489.02,1034.00 482.57,1044.99 474.79,1055.08 465.80,1064.11 455.75,1071.95 444.80,1078.46">
        <lane id="813_0" index="0" speed="13.89" length="138.69" shape="497.40,959.40 500.21,971.77 501.48,984.65 501.12,997.60 499.14,1010.38 495.56,1022.83 490.45,1034.72 483.90,1045.89 476.00,1056.14 466.86,1065.31 456.65,1073.27 448.49,1078.13"/>
    </edge>
    <edge id="845" from="778" to="844" priority="-1" shape="491.45,947.63 473.55,940.02 455.19,933.60 436.45,928.40 417.41,924.43 398.16,921.72 378.76,920.27 359.31,920.09 339.90,921.19 320.59,923.55 301.48,927.17 282.65,932.03 264.18,938.12">
        <lane id="845_0" index="0" speed="13.89" length="217.45" shape="477.34,943.37 472.97,941.51 454.71,935.13 436.07,929.96 417.13,926.01 397.99,923.31 378.69,921.87 359.35,921.69 340.04,922.78 320.84,925.13 301.83,928.73 283.10,933.57 264.80,939.60"/>
    </edge>
    <edge id="864" from="793" to="863" priority="-1" shape="677.45,465.29 674.05,458.36 669.99,451.80 665.31,445.67 660.04,440.02 654.25,434.93 647.98,430.42 641.30,426.56 634.28,423.37 626.97,420.88 619.45,419.13 611.80,418.12 604.09,417.87">
        <lane id="864_0" index="0" speed="13.89" length="63.83" shape="662.72,445.24 658.92,441.17 653.25,436.18 647.11,431.77 640.57,427.98 633.69,424.86 626.53,422.42 619.16,420.71 611.67,419.72 606.33,419.54"/>
    </edge>
    <edge id="890" from="793" to="889" priority="-1" shape="677.45,465.29 668.51,478.74 658.87,491.70 648.55,504.13 637.60,516.00 626.03,527.27 613.88,537.92 601.19,547.91 587.98,557.21 574.31,565.80 560.19,573.66 545.68,580.76 530.82,587.08">
        <lane id="890_0" index="0" speed="13.89" length="174.66" shape="672.23,476.03 669.82,479.66 660.13,492.69 649.75,505.18 638.75,517.12 627.12,528.45 614.90,539.15 602.15,549.19 588.87,558.54 575.13,567.18 560.93,575.08 546.35,582.22 539.05,585.32"/>
    </edge>
    <edge id="996" from="766" to="812" priority="-1" shape="632.91,1175.01 614.35,1175.78 595.80,1174.80 577.42,1172.09 559.37,1167.68 541.82,1161.60 524.91,1153.90 508.80,1144.65 493.63,1133.93 479.52,1121.85 466.61,1108.49 455.00,1093.99 444.80,1078.46">
        <lane id="996_0" index="0" speed="13.89" length="206.38" shape="618.14,1177.22 614.34,1177.38 595.64,1176.39 577.11,1173.66 558.92,1169.22 541.23,1163.09 524.18,1155.32 507.94,1146.00 492.65,1135.19 478.42,1123.02 465.41,1109.55 453.70,1094.93 445.30,1082.14"/>
    </edge>

    <junction id="1" type="priority" x="1114.07" y="830.37" incLanes="-17_0 -5_0 -3_0" intLanes=":1_0_0 :1_9_0 :1_10_0 :1_3_0 :1_4_0 :1_5_0 :1_6_0 :1_7_0 :1_11_0" shape="1125.18,826.35 1121.45,821.15 1117.62,823.63 1114.51,825.05 1111.68,825.62 1108.68,825.61 1105.08,825.25 1100.44,824.78 1099.24,831.10 1102.08,831.62 1104.16,832.64 1105.47,834.16 1106.02,836.18 1105.81,838.69 1104.84,841.71 1110.46,844.86 1112.45,840.17 1114.15,836.74 1115.91,834.09 1118.09,831.78 1121.06,829.35" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1005" type="priority" x="645.94" y="731.82" incLanes="1006_0 1119_0 -1132_0" intLanes=":1005_0_0 :1005_1_0 :1005_2_0 :1005_3_0 :1005_4_0 :1005_9_0 :1005_6_0 :1005_10_0 :1005_11_0" shape="655.36,746.55 660.43,742.34 657.03,739.48 654.15,736.31 651.80,732.84 649.98,729.06 648.68,724.97 647.91,720.58 641.55,721.29 642.26,727.14 642.77,731.55 642.93,735.22 642.56,738.82 641.51,743.04 639.63,748.54 646.02,749.34 646.84,746.99 647.95,745.38 649.36,744.54 651.06,744.45 653.06,745.12" radius="10.00">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1131" type="priority" x="577.60" y="804.68" incLanes="1132_0 -1552_0 -1534_0" intLanes=":1131_0_0 :1131_9_0 :1131_10_0 :1131_3_0 :1131_4_0 :1131_5_0 :1131_6_0 :1131_7_0 :1131_11_0" shape="589.16,805.50 587.95,799.17 584.39,799.87 580.59,799.81 576.54,799.00 572.25,797.44 567.71,795.12 562.93,792.05 559.64,797.57 561.71,799.24 562.86,800.72 563.10,802.00 562.43,803.08 560.84,803.97 558.35,804.66 559.25,811.01 565.63,809.88 570.40,809.26 574.35,808.83 578.27,808.28 582.94,807.27" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="121" type="priority" x="1328.13" y="478.77" incLanes="-158_0 -178_0 -154_0 122_0" intLanes=":121_0_0 :121_1_0 :121_16_0 :121_17_0 :121_4_0 :121_5_0 :121_6_0 :121_7_0 :121_8_0 :121_9_0 :121_18_0 :121_19_0 :121_12_0 :121_13_0 :121_14_0 :121_15_0" shape="1342.09,490.01 1344.99,484.30 1342.82,482.77 1341.55,481.29 1341.21,479.87 1341.79,478.49 1343.28,477.16 1345.69,475.88 1343.60,469.81 1338.26,472.09 1334.05,473.57 1330.39,474.23 1326.72,474.05 1322.45,473.01 1317.01,471.08 1314.72,477.05 1317.47,478.42 1319.51,480.14 1320.83,482.20 1321.43,484.62 1321.32,487.38 1320.49,490.49 1326.51,492.67 1327.92,489.89 1329.80,488.04 1332.16,487.13 1335.00,487.16 1338.31,488.12" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0000011000000110" foes="0011111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000001000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011101000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011000111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="1370" type="priority" x="619.70" y="279.54" incLanes="1400_0 1371_0 -1422_0" intLanes=":1370_0_0 :1370_9_0 :1370_10_0 :1370_3_0 :1370_4_0 :1370_5_0 :1370_6_0 :1370_7_0 :1370_11_0" shape="633.28,280.63 632.15,274.32 629.05,274.34 626.38,273.60 624.13,272.13 622.31,269.90 620.92,266.93 619.95,263.21 613.66,264.37 613.92,267.08 613.58,269.09 612.65,270.41 611.11,271.04 608.98,270.96 606.30,270.22 603.74,276.09 609.77,278.34 614.33,279.95 618.20,280.95 622.14,281.37 626.91,281.26" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1381" type="priority" x="1428.66" y="822.22" incLanes="1382_0 -1560_0 -1556_0" intLanes=":1381_0_0 :1381_9_0 :1381_10_0 :1381_3_0 :1381_4_0 :1381_5_0 :1381_6_0 :1381_7_0 :1381_11_0" shape="1431.37,841.31 1437.42,839.08 1437.01,836.65 1437.16,834.89 1437.87,833.80 1439.13,833.37 1440.94,833.60 1443.31,834.50 1446.57,828.96 1442.01,826.57 1438.04,823.91 1434.66,820.98 1431.85,817.79 1429.63,814.34 1427.99,810.62 1421.95,812.73 1424.12,818.76 1425.80,823.21 1427.17,826.87 1428.43,830.56 1429.77,835.10" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1396" type="priority" x="420.76" y="586.31" incLanes="-1598_0 1397_0 -1604_0" intLanes=":1396_0_0 :1396_1_0 :1396_2_0 :1396_3_0 :1396_4_0 :1396_9_0 :1396_6_0 :1396_10_0 :1396_11_0" shape="421.01,599.68 427.19,598.04 426.68,595.06 426.84,592.46 427.66,590.24 429.15,588.39 431.31,586.93 434.13,585.85 432.38,579.69 428.12,580.87 424.80,581.59 421.99,581.79 419.23,581.37 416.09,580.26 412.12,578.39 409.25,584.10 412.02,585.76 414.46,587.80 416.58,590.21 418.38,592.99 419.86,596.15" radius="9.84">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1421" type="priority" x="432.67" y="261.92" incLanes="1422_0 -1710_0" intLanes=":1421_0_0 :1421_1_0" shape="433.71,264.97 432.30,258.72 431.81,258.84 431.64,258.89 431.47,258.95 431.28,259.04 431.01,259.16" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="145" type="priority" x="980.96" y="597.93" incLanes="146_0 -180_0 -188_0" intLanes=":145_0_0 :145_9_0 :145_10_0 :145_3_0 :145_4_0 :145_5_0 :145_6_0 :145_7_0 :145_11_0" shape="992.08,594.29 988.51,588.98 984.45,590.97 979.40,592.11 973.36,592.42 966.33,591.90 958.32,590.53 949.31,588.32 948.30,594.68 948.13,599.30 948.70,605.71 958.26,604.22 965.59,603.59 971.67,603.06 977.46,601.85 983.94,599.18" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="153" type="priority" x="1158.03" y="342.01" incLanes="154_0 -193_0 -211_0" intLanes=":153_0_0 :153_1_0 :153_9_0 :153_3_0 :153_10_0 :153_11_0 :153_6_0 :153_7_0 :153_8_0" shape="1162.51,354.63 1167.86,351.11 1152.95,328.99 1147.74,332.73 1149.04,335.30 1149.63,337.74 1149.50,340.06 1148.66,342.24 1147.11,344.30 1144.85,346.23 1148.05,351.81 1150.83,350.19 1153.47,349.41 1155.96,349.46 1158.29,350.35 1160.48,352.07" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="1531" type="priority" x="207.89" y="1006.18" incLanes="1532_0" intLanes=":1531_0_0" shape="207.89,1006.18 211.05,1006.69 207.89,1006.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1551" type="priority" x="460.55" y="640.68" incLanes="1552_0" intLanes=":1551_0_0" shape="460.55,640.68 457.42,641.34 460.55,640.68">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1555" type="priority" x="1453.92" y="683.36" incLanes="1556_0" intLanes=":1555_0_0" shape="1453.92,683.36 1451.47,681.31 1453.92,683.36">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1559" type="priority" x="1636.83" y="823.65" incLanes="1560_0" intLanes=":1559_0_0" shape="1636.83,823.65 1635.24,820.87 1636.83,823.65">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="157" type="priority" x="1405.48" y="559.24" incLanes="158_0 440_0" intLanes=":157_0_0 :157_1_0" shape="1406.74,554.33 1400.93,557.00 1402.35,563.24 1404.61,562.50 1406.25,561.47 1407.29,560.13 1407.72,558.50 1407.53,556.56" radius="10.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1593" type="priority" x="1040.33" y="513.08" incLanes="1594_0" intLanes=":1593_0_0" shape="1040.33,513.08 1043.41,513.93 1040.33,513.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1597" type="priority" x="365.50" y="788.68" incLanes="-1937_0 1598_0" intLanes=":1597_0_0 :1597_1_0" shape="364.39,792.71 369.66,789.08 365.17,784.51 363.38,787.10 363.06,788.45 363.12,789.83 363.56,791.25" radius="8.40">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="16" type="priority" x="1189.50" y="615.53" incLanes="17_0 -122_0 -146_0" intLanes=":16_0_0 :16_9_0 :16_10_0 :16_3_0 :16_4_0 :16_5_0 :16_6_0 :16_7_0 :16_11_0" shape="1189.78,628.37 1195.94,626.64 1195.41,623.78 1195.52,621.26 1196.26,619.07 1197.64,617.21 1199.65,615.68 1202.30,614.49 1200.21,608.44 1196.99,609.31 1193.94,609.62 1191.07,609.38 1188.37,608.60 1185.84,607.26 1183.48,605.36 1179.06,610.00 1182.33,613.19 1184.62,615.75 1186.23,618.10 1187.44,620.69 1188.52,623.96" radius="9.42">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1603" type="priority" x="315.05" y="433.69" incLanes="1604_0 1710_0 -1948_0" intLanes=":1603_0_0 :1603_1_0 :1603_9_0 :1603_3_0 :1603_10_0 :1603_11_0 :1603_6_0 :1603_7_0 :1603_8_0" shape="313.07,445.23 319.43,444.55 318.86,438.82 318.57,434.57 318.50,431.06 318.63,427.54 318.92,423.27 319.32,417.52 312.93,417.10 312.53,419.73 311.74,421.54 310.56,422.54 308.97,422.72 307.00,422.09 304.63,420.65 300.44,425.52 303.96,428.35 306.91,431.36 309.29,434.55 311.12,437.93 312.37,441.49" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="177" type="priority" x="1449.36" y="360.10" incLanes="-1935_0 178_0" intLanes=":177_0_0 :177_1_0" shape="1452.41,358.84 1446.08,359.76 1452.08,361.97 1452.46,360.85 1452.54,360.43 1452.55,360.01 1452.50,359.51" radius="2.54">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="179" type="priority" x="813.46" y="433.72" incLanes="180_0 -221_0 -231_0" intLanes=":179_0_0 :179_1_0 :179_2_0 :179_3_0 :179_4_0 :179_9_0 :179_6_0 :179_10_0 :179_11_0" shape="812.84,448.38 819.13,447.25 818.92,444.51 819.33,442.28 820.38,440.55 822.06,439.33 824.37,438.61 827.31,438.40 828.08,432.01 822.03,431.78 817.51,431.42 813.78,431.16 810.09,431.23 805.70,431.87 799.88,433.31 801.12,439.61 804.13,439.10 806.71,439.38 808.88,440.44 810.62,442.30 811.94,444.95" radius="10.00">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1829" type="priority" x="1336.11" y="155.47" incLanes="1935_0 -2073_0 1830_0" intLanes=":1829_0_0 :1829_1_0 :1829_2_0 :1829_3_0 :1829_4_0 :1829_9_0 :1829_6_0 :1829_10_0 :1829_11_0" shape="1344.66,166.93 1348.80,162.05 1346.76,159.96 1345.53,157.84 1345.13,155.70 1345.53,153.53 1346.76,151.33 1348.80,149.11 1344.85,144.04 1324.35,161.27 1328.49,166.15 1331.06,164.37 1333.67,163.35 1336.34,163.10 1339.06,163.62 1341.83,164.89" radius="10.00">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1831" type="priority" x="1030.76" y="160.01" incLanes="1832_0" intLanes=":1831_0_0" shape="1030.76,160.01 1027.79,161.20 1030.76,160.01">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="187" type="priority" x="830.99" y="719.49" incLanes="190_0 188_0 -232_0 -234_0" intLanes=":187_0_0 :187_1_0 :187_2_0 :187_3_0 :187_4_0 :187_5_0 :187_16_0 :187_17_0 :187_8_0 :187_9_0 :187_10_0 :187_11_0 :187_12_0 :187_13_0 :187_18_0 :187_19_0" shape="831.74,736.55 837.96,735.07 836.57,729.16 835.67,724.66 835.32,720.89 835.58,717.13 836.52,712.69 838.20,706.88 832.08,705.00 830.95,707.78 829.51,709.73 827.76,710.85 825.71,711.15 823.34,710.62 820.67,709.27 817.28,714.69 819.94,716.78 821.56,719.08 822.14,721.58 821.67,724.29 820.16,727.20 817.61,730.32 822.74,734.22 824.87,732.32 826.75,731.33 828.37,731.26 829.75,732.10 830.87,733.87" radius="10.00">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110000001100000" foes="0110001111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011000000000000" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000100" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110100" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100011" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000000110000" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="192" type="priority" x="1127.94" y="238.28" incLanes="-1830_0 -1832_0 193_0" intLanes=":192_0_0 :192_1_0 :192_9_0 :192_3_0 :192_10_0 :192_11_0 :192_6_0 :192_7_0 :192_8_0" shape="1139.93,240.85 1139.59,234.46 1134.71,234.77 1131.07,235.02 1128.06,235.09 1125.09,234.86 1121.54,234.23 1116.81,233.06 1115.74,239.40 1118.32,240.32 1120.43,241.57 1122.08,243.15 1123.26,245.07 1123.97,247.33 1124.21,249.92 1130.61,250.30 1130.86,247.55 1131.63,245.27 1132.92,243.46 1134.74,242.12 1137.07,241.25" radius="8.97">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="1947" type="priority" x="147.75" y="392.47" incLanes="-2186_0 1948_0 -2232_0 -2182_0" intLanes=":1947_0_0 :1947_16_0 :1947_17_0 :1947_18_0 :1947_4_0 :1947_5_0 :1947_6_0 :1947_7_0 :1947_8_0 :1947_9_0 :1947_10_0 :1947_11_0 :1947_12_0 :1947_13_0 :1947_14_0 :1947_19_0" shape="154.76,406.24 159.73,402.22 157.92,399.57 157.06,397.32 157.16,395.45 158.21,393.98 160.23,392.90 163.20,392.21 161.76,385.95 158.61,386.05 156.28,385.33 154.78,383.80 154.11,381.44 154.26,378.26 155.25,374.27 148.92,373.03 147.98,375.39 146.95,376.86 145.81,377.44 144.58,377.13 143.24,375.92 141.81,373.83 136.09,376.72 139.76,383.20 142.40,388.06 144.60,392.04 146.99,395.90 150.17,400.38" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000000000000" foes="0111110001100000" cont="1"/>
        <request index="2"  response="0110000000000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0100000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0100000000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011000000000110" foes="0011111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0010000000000100" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110100" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100011" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000011000111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="2" type="priority" x="1127.27" y="922.40" incLanes="-264_0 3_0 -569_0" intLanes=":2_0_0 :2_9_0 :2_10_0 :2_3_0 :2_4_0 :2_5_0 :2_6_0 :2_7_0 :2_11_0" shape="1136.49,928.75 1138.50,922.65 1132.90,921.13 1128.81,919.51 1125.72,917.49 1123.12,914.78 1120.51,911.10 1117.38,906.15 1112.76,910.83 1114.01,913.19 1114.50,915.10 1114.24,916.54 1113.22,917.52 1111.46,918.04 1108.94,918.10 1108.56,924.49 1114.57,924.87 1119.01,925.23 1122.66,925.70 1126.28,926.37 1130.63,927.35" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="2068" type="priority" x="999.11" y="1162.53" incLanes="-2271_0 2069_0 -2277_0" intLanes=":2068_0_0 :2068_1_0 :2068_9_0 :2068_3_0 :2068_10_0 :2068_11_0 :2068_6_0 :2068_7_0 :2068_8_0" shape="1010.19,1170.31 1012.52,1164.35 1006.74,1162.15 1002.35,1160.74 998.62,1159.96 994.80,1159.67 990.17,1159.74 983.98,1160.00 984.26,1166.40 987.08,1166.52 989.19,1167.19 990.59,1168.40 991.29,1170.14 991.28,1172.42 990.56,1175.24 996.49,1177.67 997.95,1174.35 999.74,1171.87 1001.86,1170.23 1004.30,1169.42 1007.08,1169.44" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="2072" type="priority" x="1380.23" y="69.79" incLanes="2073_0" intLanes=":2072_0_0" shape="1380.23,69.79 1377.03,69.66 1380.23,69.79">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="210" type="priority" x="1100.99" y="443.69" incLanes="211_0 -238_0 -1594_0" intLanes=":210_0_0 :210_9_0 :210_10_0 :210_3_0 :210_4_0 :210_5_0 :210_6_0 :210_7_0 :210_11_0" shape="1104.09,430.89 1097.67,431.06 1096.68,434.63 1094.24,437.67 1090.36,440.20 1085.03,442.20 1078.27,443.68 1070.05,444.64 1071.24,450.97 1073.07,455.97 1075.68,462.02 1084.17,455.32 1091.15,449.23 1096.64,443.73 1100.62,438.85 1103.11,434.57" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="2181" type="priority" x="0.00" y="245.63" incLanes="2182_0" intLanes=":2181_0_0" shape="0.00,245.63 -1.43,248.49 0.00,245.63">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2185" type="priority" x="148.33" y="608.02" incLanes="2186_0" intLanes=":2185_0_0" shape="148.33,608.02 150.83,610.02 148.33,608.02">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="220" type="priority" x="936.88" y="372.40" incLanes="238_0 -577_0 221_0" intLanes=":220_0_0 :220_1_0 :220_9_0 :220_3_0 :220_10_0 :220_11_0 :220_6_0 :220_7_0 :220_8_0" shape="942.34,386.99 947.75,383.57 944.46,378.38 941.94,374.57 939.66,371.57 937.08,368.83 933.69,365.79 928.95,361.91 924.93,366.89 927.34,369.27 928.87,371.83 929.51,374.55 929.27,377.45 928.15,380.52 926.14,383.76 931.69,387.01 933.58,384.85 935.42,383.55 937.22,383.12 938.97,383.55 940.68,384.84" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="2231" type="priority" x="199.89" y="299.09" incLanes="2232_0" intLanes=":2231_0_0" shape="199.89,299.09 197.72,296.74 199.89,299.09">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2240" type="priority" x="744.14" y="1285.99" incLanes="2241_0" intLanes=":2240_0_0" shape="744.14,1285.99 747.26,1285.27 744.14,1285.99">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2252" type="priority" x="498.96" y="1311.82" incLanes="2253_0" intLanes=":2252_0_0" shape="498.96,1311.82 500.16,1314.79 498.96,1311.82">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2270" type="priority" x="1218.87" y="1099.14" incLanes="2271_0" intLanes=":2270_0_0" shape="1218.87,1099.14 1216.30,1097.24 1218.87,1099.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2276" type="priority" x="985.64" y="1315.71" incLanes="2277_0" intLanes=":2276_0_0" shape="985.64,1315.71 988.77,1315.03 985.64,1315.71">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="230" type="priority" x="711.90" y="508.59" incLanes="232_0 231_0" intLanes=":230_0_0 :230_1_0" shape="708.71,509.48 715.11,509.37 709.48,506.34 708.93,507.42 708.80,507.83 708.73,508.26 708.71,508.78" radius="2.61">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="233" type="priority" x="735.33" y="750.32" incLanes="-580_0 234_0 -1006_0" intLanes=":233_0_0 :233_1_0 :233_2_0 :233_3_0 :233_4_0 :233_9_0 :233_6_0 :233_10_0 :233_11_0" shape="735.14,765.98 741.42,764.75 741.12,761.94 741.47,759.75 742.45,758.18 744.07,757.23 746.33,756.90 749.22,757.20 751.10,751.04 744.68,749.87 739.81,749.22 735.74,749.16 731.73,749.77 727.03,751.12 720.88,753.29 723.83,759.03 726.72,758.28 729.21,758.29 731.30,759.07 732.98,760.61 734.26,762.91" radius="10.00">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="263" type="priority" x="1241.24" y="906.58" incLanes="-295_0 -327_0 264_0 -275_0" intLanes=":263_0_0 :263_1_0 :263_2_0 :263_3_0 :263_4_0 :263_5_0 :263_6_0 :263_16_0 :263_8_0 :263_17_0 :263_18_0 :263_19_0 :263_12_0 :263_13_0 :263_14_0 :263_15_0" shape="1252.50,916.15 1255.49,910.49 1252.99,908.87 1251.38,907.13 1250.66,905.25 1250.83,903.26 1251.90,901.13 1253.85,898.89 1249.42,894.27 1244.49,899.02 1240.77,902.48 1237.55,905.17 1234.13,907.58 1229.80,910.22 1223.86,913.60 1227.45,918.92 1229.93,917.77 1231.85,917.39 1233.21,917.79 1234.01,918.98 1234.26,920.94 1233.94,923.67 1240.16,925.24 1241.25,921.04 1242.73,917.92 1244.59,915.87 1246.84,914.89 1249.47,914.99" radius="10.00">
        <request index="0"  response="0000010000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111010001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110001101100000" foes="0110001111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0000000000000000" foes="0011111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000001110000" foes="0110000001111100" cont="1"/>
        <request index="10" response="0000000001100000" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000001000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011101000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110000" foes="0000011000111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="274" type="priority" x="1253.60" y="1062.78" incLanes="275_0" intLanes=":274_0_0" shape="1253.60,1062.78 1256.54,1061.52 1253.60,1062.78">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="294" type="priority" x="1432.78" y="911.59" incLanes="-1382_0 295_0" intLanes=":294_0_0 :294_1_0" shape="1436.26,910.97 1430.07,909.32 1432.77,915.12 1434.36,914.10 1435.00,913.45 1435.53,912.72 1435.95,911.89" radius="4.68">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="326" type="priority" x="1275.08" y="695.76" incLanes="327_0 -440_0" intLanes=":326_0_0 :326_1_0" shape="1272.77,698.23 1278.43,695.24 1272.13,694.10 1271.91,695.68 1271.94,696.25 1272.09,696.80 1272.36,697.43" radius="3.46">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="4" type="priority" x="989.78" y="881.03" incLanes="5_0 -190_0 -599_0" intLanes=":4_0_0 :4_9_0 :4_10_0 :4_3_0 :4_4_0 :4_5_0 :4_6_0 :4_7_0 :4_11_0" shape="999.43,872.88 994.16,869.19 991.79,871.54 989.23,873.30 986.50,874.48 983.59,875.08 980.50,875.10 977.22,874.53 975.65,880.73 978.50,881.74 980.58,883.12 981.91,884.88 982.48,887.00 982.28,889.50 981.33,892.36 987.19,894.93 989.28,889.95 990.78,886.20 992.11,883.15 993.71,880.26 996.01,877.02" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="568" type="priority" x="939.42" y="1057.07" incLanes="569_0" intLanes=":568_0_0" shape="939.42,1057.07 942.51,1057.91 939.42,1057.07">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="576" type="priority" x="820.69" y="189.84" incLanes="577_0 -612_0 -654_0 -610_0" intLanes=":576_0_0 :576_1_0 :576_16_0 :576_17_0 :576_4_0 :576_5_0 :576_6_0 :576_7_0 :576_8_0 :576_9_0 :576_18_0 :576_19_0 :576_12_0 :576_13_0 :576_14_0 :576_15_0" shape="822.63,210.65 828.86,209.12 826.15,199.82 824.61,192.76 824.08,186.79 824.41,180.76 825.47,173.53 827.09,163.94 820.71,163.29 820.19,165.58 819.53,166.99 818.75,167.52 817.82,167.17 816.77,165.95 815.58,163.84 809.28,165.54 812.18,172.54 813.98,179.58 814.68,186.65 814.28,193.74 812.78,200.87 810.18,208.03 816.23,210.18 817.43,207.86 818.57,206.51 819.67,206.11 820.71,206.67 821.70,208.18" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011000111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="579" type="priority" x="693.03" y="963.10" incLanes="-767_0 -757_0 580_0 -779_0" intLanes=":579_0_0 :579_1_0 :579_2_0 :579_3_0 :579_4_0 :579_5_0 :579_16_0 :579_17_0 :579_8_0 :579_9_0 :579_10_0 :579_11_0 :579_12_0 :579_13_0 :579_18_0 :579_19_0" shape="696.20,1006.24 702.56,1004.92 706.92,1003.52 713.21,1001.56 707.38,991.07 703.20,981.61 700.66,973.17 699.76,965.75 700.51,959.36 702.91,954.00 697.57,950.46 695.64,952.87 693.55,954.53 691.28,955.44 688.84,955.60 686.23,955.02 683.44,953.70 680.18,959.20 684.74,962.95 688.55,968.33 691.60,975.36 693.89,984.01 695.42,994.31" radius="10.00">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110001101100000" foes="0110001111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011000000000000" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100011" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000000110000" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="598" type="priority" x="836.43" y="1060.05" incLanes="-2069_0 599_0 757_0" intLanes=":598_0_0 :598_1_0 :598_2_0 :598_3_0 :598_4_0 :598_9_0 :598_6_0 :598_10_0 :598_11_0" shape="837.87,1071.60 843.75,1069.10 842.94,1066.59 842.71,1064.26 843.05,1062.11 843.98,1060.14 845.50,1058.35 847.59,1056.74 844.16,1051.34 840.55,1053.61 837.77,1055.19 835.34,1056.24 832.79,1056.92 829.64,1057.38 825.40,1057.78 825.95,1064.16 828.62,1064.17 831.02,1064.66 833.15,1065.66 835.00,1067.15 836.57,1069.13" radius="8.48">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="609" type="priority" x="723.47" y="295.53" incLanes="610_0 -1400_0 -794_0" intLanes=":609_0_0 :609_9_0 :609_10_0 :609_3_0 :609_4_0 :609_5_0 :609_6_0 :609_7_0 :609_11_0" shape="735.32,293.68 732.69,287.85 729.75,288.89 726.67,289.44 723.43,289.48 720.04,289.03 716.49,288.08 712.79,286.63 709.81,292.31 712.45,293.81 714.26,295.55 715.23,297.53 715.37,299.76 714.68,302.23 713.15,304.95 718.43,308.56 721.18,304.56 723.36,301.61 725.42,299.38 727.80,297.54 730.95,295.75" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="611" type="priority" x="913.46" y="0.00" incLanes="612_0" intLanes=":611_0_0" shape="913.46,0.00 911.25,-2.31 913.46,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="653" type="priority" x="718.03" y="91.19" incLanes="654_0 -1371_0" intLanes=":653_0_0 :653_1_0" shape="718.38,94.55 719.78,88.30 718.26,88.03 717.70,88.03 717.16,88.14 716.53,88.37 715.73,88.72" radius="3.35">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="766" type="priority" x="632.91" y="1175.01" incLanes="-2241_0 767_0 -996_0 -2253_0" intLanes=":766_0_0 :766_1_0 :766_16_0 :766_17_0 :766_4_0 :766_5_0 :766_6_0 :766_7_0 :766_8_0 :766_9_0 :766_18_0 :766_19_0 :766_12_0 :766_13_0 :766_14_0 :766_15_0" shape="647.37,1181.78 648.80,1175.51 646.21,1174.39 644.47,1173.08 643.57,1171.57 643.52,1169.87 644.33,1167.97 645.98,1165.88 641.33,1161.48 637.41,1165.51 634.19,1168.36 631.14,1170.27 627.76,1171.43 623.53,1172.08 617.94,1172.43 618.20,1178.82 621.16,1178.96 623.36,1179.63 624.81,1180.85 625.51,1182.61 625.45,1184.91 624.64,1187.76 630.63,1190.03 632.39,1186.38 634.57,1183.63 637.15,1181.80 640.15,1180.88 643.56,1180.88" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011000111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="778" type="priority" x="491.45" y="947.63" incLanes="-813_0 779_0 -805_0 -845_0" intLanes=":778_0_0 :778_1_0 :778_16_0 :778_17_0 :778_4_0 :778_5_0 :778_6_0 :778_7_0 :778_8_0 :778_9_0 :778_18_0 :778_19_0 :778_12_0 :778_13_0 :778_14_0 :778_15_0" shape="492.86,961.05 498.92,958.85 498.51,955.72 498.77,952.93 499.69,950.46 501.29,948.32 503.55,946.51 506.49,945.04 504.10,939.10 501.31,939.94 499.02,940.03 497.22,939.36 495.91,937.94 495.10,935.76 494.78,932.83 488.37,932.60 488.18,935.65 487.46,937.90 486.20,939.36 484.40,940.02 482.08,939.88 479.22,938.95 476.71,944.84 480.99,946.92 484.64,949.25 487.65,951.83 490.02,954.65 491.76,957.73" radius="10.00">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0011111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011000111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="793" type="priority" x="677.45" y="465.29" incLanes="794_0 -864_0 -890_0" intLanes=":793_0_0 :793_9_0 :793_10_0 :793_3_0 :793_4_0 :793_5_0 :793_6_0 :793_7_0 :793_11_0" shape="679.50,440.52 673.11,440.97 672.97,443.37 672.49,444.95 671.67,445.71 670.52,445.63 669.03,444.73 667.20,443.00 661.23,445.99 665.51,451.13 668.55,456.05 670.34,460.73 670.88,465.17 670.18,469.39 668.23,473.38 673.56,476.92 677.56,470.17 679.68,464.75 680.43,459.87 680.31,454.74 679.83,448.55" radius="10.00">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="804" type="priority" x="465.85" y="859.07" incLanes="805_0 1534_0 1937_0" intLanes=":804_0_0 :804_9_0 :804_10_0 :804_3_0 :804_4_0 :804_5_0 :804_6_0 :804_7_0 :804_11_0" shape="469.35,870.21 474.64,866.60 473.40,864.11 472.76,861.75 472.71,859.53 473.27,857.44 474.41,855.49 476.16,853.67 471.72,849.04 469.26,850.92 466.78,852.34 464.29,853.29 461.78,853.78 459.26,853.81 456.73,853.38 455.11,859.57 458.83,860.61 461.61,861.64 463.74,862.88 465.53,864.57 467.30,866.94" radius="8.47">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="812" type="priority" x="444.80" y="1078.46" incLanes="996_0 813_0" intLanes=":812_0_0 :812_1_0" shape="443.96,1083.01 449.31,1079.50 446.04,1074.00 444.39,1075.20 443.25,1076.52 442.65,1077.96 442.56,1079.53 443.00,1081.21" radius="10.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="844" type="priority" x="264.18" y="938.12" incLanes="845_0 -1532_0" intLanes=":844_0_0 :844_1_0" shape="265.30,941.12 263.30,935.04 262.97,935.16 265.15,941.17" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="863" type="priority" x="604.09" y="417.87" incLanes="864_0 -1397_0" intLanes=":863_0_0 :863_1_0" shape="606.28,421.14 606.48,414.75 603.76,415.14 602.64,415.71 601.69,416.52 600.91,417.58 600.29,418.88" radius="7.16">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="889" type="priority" x="530.82" y="587.08" incLanes="-1119_0 890_0" intLanes=":889_0_0 :889_1_0" shape="537.56,592.83 539.67,586.79 537.17,580.90 532.96,583.03 530.46,585.10 529.66,587.12 530.58,589.08 533.21,590.98" radius="10.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":1_9_0" type="internal" x="1122.35" y="825.82" incLanes=":1_1_0 -3_0" intLanes=":1_4_0 :1_5_0 :1_6_0 :1_7_0"/>
    <junction id=":1_10_0" type="internal" x="1122.93" y="825.09" incLanes=":1_2_0 -3_0 -5_0" intLanes=":1_3_0 :1_7_0"/>
    <junction id=":1_11_0" type="internal" x="1107.54" y="841.84" incLanes=":1_8_0 -17_0 -5_0" intLanes=":1_0_0 :1_4_0"/>
    <junction id=":1005_9_0" type="internal" x="645.66" y="722.04" incLanes=":1005_5_0 -1132_0 1006_0" intLanes=":1005_1_0 :1005_6_0"/>
    <junction id=":1005_10_0" type="internal" x="642.42" y="745.83" incLanes=":1005_7_0 1119_0" intLanes=":1005_1_0 :1005_2_0 :1005_3_0 :1005_4_0"/>
    <junction id=":1005_11_0" type="internal" x="642.18" y="747.64" incLanes=":1005_8_0 1006_0 1119_0" intLanes=":1005_0_0 :1005_4_0"/>
    <junction id=":1131_9_0" type="internal" x="581.90" y="804.75" incLanes=":1131_1_0 -1534_0" intLanes=":1131_4_0 :1131_5_0 :1131_6_0 :1131_7_0"/>
    <junction id=":1131_10_0" type="internal" x="587.52" y="803.35" incLanes=":1131_2_0 -1534_0 -1552_0" intLanes=":1131_3_0 :1131_7_0"/>
    <junction id=":1131_11_0" type="internal" x="559.87" y="806.88" incLanes=":1131_8_0 -1552_0 1132_0" intLanes=":1131_0_0 :1131_4_0"/>
    <junction id=":121_16_0" type="internal" x="1339.61" y="486.10" incLanes=":121_2_0 -154_0" intLanes=":121_5_0 :121_6_0 :121_7_0 :121_8_0 :121_9_0 :121_13_0 :121_14_0"/>
    <junction id=":121_17_0" type="internal" x="1342.11" y="487.32" incLanes=":121_3_0 -154_0 -178_0 122_0" intLanes=":121_4_0 :121_9_0 :121_14_0"/>
    <junction id=":121_18_0" type="internal" x="1322.01" y="475.71" incLanes=":121_10_0 -158_0" intLanes=":121_0_0 :121_1_0 :121_5_0 :121_6_0 :121_13_0 :121_14_0 :121_15_0"/>
    <junction id=":121_19_0" type="internal" x="1317.27" y="473.75" incLanes=":121_11_0 -158_0 -178_0 122_0" intLanes=":121_1_0 :121_6_0 :121_12_0"/>
    <junction id=":1370_9_0" type="internal" x="625.02" y="278.08" incLanes=":1370_1_0 -1422_0" intLanes=":1370_4_0 :1370_5_0 :1370_6_0 :1370_7_0"/>
    <junction id=":1370_10_0" type="internal" x="631.67" y="278.48" incLanes=":1370_2_0 -1422_0 1371_0" intLanes=":1370_3_0 :1370_7_0"/>
    <junction id=":1370_11_0" type="internal" x="606.36" y="272.78" incLanes=":1370_8_0 1371_0 1400_0" intLanes=":1370_0_0 :1370_4_0"/>
    <junction id=":1381_9_0" type="internal" x="1432.38" y="836.52" incLanes=":1381_1_0 -1556_0" intLanes=":1381_4_0 :1381_5_0 :1381_6_0 :1381_7_0"/>
    <junction id=":1381_10_0" type="internal" x="1433.22" y="839.34" incLanes=":1381_2_0 -1556_0 -1560_0" intLanes=":1381_3_0 :1381_7_0"/>
    <junction id=":1381_11_0" type="internal" x="1426.12" y="812.54" incLanes=":1381_8_0 -1560_0 1382_0" intLanes=":1381_0_0 :1381_4_0"/>
    <junction id=":1396_9_0" type="internal" x="432.32" y="583.86" incLanes=":1396_5_0 -1598_0 -1604_0" intLanes=":1396_1_0 :1396_6_0"/>
    <junction id=":1396_10_0" type="internal" x="413.35" y="581.08" incLanes=":1396_7_0 1397_0" intLanes=":1396_1_0 :1396_2_0 :1396_3_0 :1396_4_0"/>
    <junction id=":1396_11_0" type="internal" x="412.03" y="580.91" incLanes=":1396_8_0 -1598_0 1397_0" intLanes=":1396_0_0 :1396_4_0"/>
    <junction id=":145_9_0" type="internal" x="976.76" y="596.94" incLanes=":145_1_0 -188_0" intLanes=":145_4_0 :145_5_0 :145_6_0 :145_7_0"/>
    <junction id=":145_10_0" type="internal" x="989.75" y="592.97" incLanes=":145_2_0 -180_0 -188_0" intLanes=":145_3_0 :145_7_0"/>
    <junction id=":145_11_0" type="internal" x="949.45" y="601.54" incLanes=":145_8_0 -180_0 146_0" intLanes=":145_0_0 :145_4_0"/>
    <junction id=":153_9_0" type="internal" x="1163.86" y="352.31" incLanes=":153_2_0 -193_0 -211_0" intLanes=":153_3_0 :153_7_0"/>
    <junction id=":153_10_0" type="internal" x="1153.29" y="333.65" incLanes=":153_4_0 154_0" intLanes=":153_0_0 :153_1_0 :153_7_0 :153_8_0"/>
    <junction id=":153_11_0" type="internal" x="1151.70" y="331.37" incLanes=":153_5_0 -211_0 154_0" intLanes=":153_1_0 :153_6_0"/>
    <junction id=":16_9_0" type="internal" x="1190.95" y="625.15" incLanes=":16_1_0 -146_0" intLanes=":16_4_0 :16_5_0 :16_6_0 :16_7_0"/>
    <junction id=":16_10_0" type="internal" x="1191.73" y="626.68" incLanes=":16_2_0 -122_0 -146_0" intLanes=":16_3_0 :16_7_0"/>
    <junction id=":16_11_0" type="internal" x="1182.69" y="607.93" incLanes=":16_8_0 -122_0 17_0" intLanes=":16_0_0 :16_4_0"/>
    <junction id=":1603_9_0" type="internal" x="315.33" y="443.78" incLanes=":1603_2_0 -1948_0 1710_0" intLanes=":1603_3_0 :1603_7_0"/>
    <junction id=":1603_10_0" type="internal" x="316.87" y="421.57" incLanes=":1603_4_0 1604_0" intLanes=":1603_0_0 :1603_1_0 :1603_7_0 :1603_8_0"/>
    <junction id=":1603_11_0" type="internal" x="316.84" y="418.56" incLanes=":1603_5_0 -1948_0 1604_0" intLanes=":1603_1_0 :1603_6_0"/>
    <junction id=":179_9_0" type="internal" x="826.48" y="435.93" incLanes=":179_5_0 -231_0 180_0" intLanes=":179_1_0 :179_6_0"/>
    <junction id=":179_10_0" type="internal" x="807.84" y="434.59" incLanes=":179_7_0 -221_0" intLanes=":179_1_0 :179_2_0 :179_3_0 :179_4_0"/>
    <junction id=":179_11_0" type="internal" x="801.52" y="435.44" incLanes=":179_8_0 -221_0 180_0" intLanes=":179_0_0 :179_4_0"/>
    <junction id=":1829_9_0" type="internal" x="1346.37" y="147.95" incLanes=":1829_5_0 1830_0 1935_0" intLanes=":1829_1_0 :1829_6_0"/>
    <junction id=":1829_10_0" type="internal" x="1329.64" y="159.84" incLanes=":1829_7_0 -2073_0" intLanes=":1829_1_0 :1829_2_0 :1829_3_0 :1829_4_0"/>
    <junction id=":1829_11_0" type="internal" x="1326.81" y="162.32" incLanes=":1829_8_0 -2073_0 1935_0" intLanes=":1829_0_0 :1829_4_0"/>
    <junction id=":187_16_0" type="internal" x="832.87" y="713.35" incLanes=":187_6_0 -234_0" intLanes=":187_1_0 :187_2_0 :187_9_0 :187_10_0 :187_11_0 :187_12_0 :187_13_0"/>
    <junction id=":187_17_0" type="internal" x="835.55" y="707.32" incLanes=":187_7_0 -232_0 -234_0 190_0" intLanes=":187_2_0 :187_8_0 :187_13_0"/>
    <junction id=":187_18_0" type="internal" x="821.13" y="729.48" incLanes=":187_14_0 188_0" intLanes=":187_1_0 :187_2_0 :187_3_0 :187_4_0 :187_5_0 :187_9_0 :187_10_0"/>
    <junction id=":187_19_0" type="internal" x="820.27" y="730.82" incLanes=":187_15_0 -232_0 188_0 190_0" intLanes=":187_0_0 :187_5_0 :187_10_0"/>
    <junction id=":192_9_0" type="internal" x="1138.60" y="238.52" incLanes=":192_2_0 -1832_0 193_0" intLanes=":192_3_0 :192_7_0"/>
    <junction id=":192_10_0" type="internal" x="1119.56" y="235.87" incLanes=":192_4_0 -1830_0" intLanes=":192_0_0 :192_1_0 :192_7_0 :192_8_0"/>
    <junction id=":192_11_0" type="internal" x="1117.60" y="235.64" incLanes=":192_5_0 -1830_0 193_0" intLanes=":192_1_0 :192_6_0"/>
    <junction id=":1947_16_0" type="internal" x="151.01" y="396.63" incLanes=":1947_1_0 -2182_0" intLanes=":1947_5_0 :1947_6_0 :1947_10_0 :1947_11_0 :1947_12_0 :1947_13_0 :1947_14_0"/>
    <junction id=":1947_17_0" type="internal" x="151.77" y="397.97" incLanes=":1947_2_0 -2182_0" intLanes=":1947_5_0 :1947_6_0 :1947_7_0 :1947_8_0 :1947_9_0 :1947_13_0 :1947_14_0"/>
    <junction id=":1947_18_0" type="internal" x="155.87" y="403.80" incLanes=":1947_3_0 -2182_0 -2232_0 1948_0" intLanes=":1947_4_0 :1947_9_0 :1947_14_0"/>
    <junction id=":1947_19_0" type="internal" x="140.21" y="375.98" incLanes=":1947_15_0 -2186_0 -2232_0 1948_0" intLanes=":1947_0_0 :1947_5_0 :1947_10_0"/>
    <junction id=":2_9_0" type="internal" x="1134.59" y="926.02" incLanes=":2_1_0 -569_0" intLanes=":2_4_0 :2_5_0 :2_6_0 :2_7_0"/>
    <junction id=":2_10_0" type="internal" x="1136.17" y="926.18" incLanes=":2_2_0 -569_0 3_0" intLanes=":2_3_0 :2_7_0"/>
    <junction id=":2_11_0" type="internal" x="1109.99" y="920.57" incLanes=":2_8_0 -264_0 3_0" intLanes=":2_0_0 :2_4_0"/>
    <junction id=":2068_9_0" type="internal" x="1010.02" y="1167.74" incLanes=":2068_2_0 -2277_0 2069_0" intLanes=":2068_3_0 :2068_7_0"/>
    <junction id=":2068_10_0" type="internal" x="991.48" y="1162.65" incLanes=":2068_4_0 -2271_0" intLanes=":2068_0_0 :2068_1_0 :2068_7_0 :2068_8_0"/>
    <junction id=":2068_11_0" type="internal" x="985.28" y="1162.35" incLanes=":2068_5_0 -2271_0 -2277_0" intLanes=":2068_1_0 :2068_6_0"/>
    <junction id=":210_9_0" type="internal" x="1094.35" y="443.30" incLanes=":210_1_0 -1594_0" intLanes=":210_4_0 :210_5_0 :210_6_0 :210_7_0"/>
    <junction id=":210_10_0" type="internal" x="1099.56" y="431.43" incLanes=":210_2_0 -1594_0 -238_0" intLanes=":210_3_0 :210_7_0"/>
    <junction id=":210_11_0" type="internal" x="1074.99" y="457.72" incLanes=":210_8_0 -238_0 211_0" intLanes=":210_0_0 :210_4_0"/>
    <junction id=":220_9_0" type="internal" x="943.73" y="384.69" incLanes=":220_2_0 -577_0 221_0" intLanes=":220_3_0 :220_7_0"/>
    <junction id=":220_10_0" type="internal" x="932.90" y="368.98" incLanes=":220_4_0 238_0" intLanes=":220_0_0 :220_1_0 :220_7_0 :220_8_0"/>
    <junction id=":220_11_0" type="internal" x="928.38" y="364.53" incLanes=":220_5_0 221_0 238_0" intLanes=":220_1_0 :220_6_0"/>
    <junction id=":233_9_0" type="internal" x="748.91" y="754.71" incLanes=":233_5_0 -1006_0 -580_0" intLanes=":233_1_0 :233_6_0"/>
    <junction id=":233_10_0" type="internal" x="730.07" y="753.68" incLanes=":233_7_0 234_0" intLanes=":233_1_0 :233_2_0 :233_3_0 :233_4_0"/>
    <junction id=":233_11_0" type="internal" x="723.06" y="754.89" incLanes=":233_8_0 -580_0 234_0" intLanes=":233_0_0 :233_4_0"/>
    <junction id=":263_16_0" type="internal" x="1251.33" y="897.99" incLanes=":263_7_0 -275_0 -295_0 264_0" intLanes=":263_2_0 :263_8_0 :263_13_0"/>
    <junction id=":263_17_0" type="internal" x="1228.81" y="913.08" incLanes=":263_9_0 -327_0" intLanes=":263_2_0 :263_3_0 :263_4_0 :263_5_0 :263_6_0 :263_13_0 :263_14_0"/>
    <junction id=":263_18_0" type="internal" x="1227.13" y="914.24" incLanes=":263_10_0 -327_0" intLanes=":263_0_0 :263_1_0 :263_5_0 :263_6_0 :263_13_0 :263_14_0 :263_15_0"/>
    <junction id=":263_19_0" type="internal" x="1226.20" y="914.92" incLanes=":263_11_0 -275_0 -295_0 -327_0" intLanes=":263_1_0 :263_6_0 :263_12_0"/>
    <junction id=":4_9_0" type="internal" x="995.73" y="874.14" incLanes=":4_1_0 -599_0" intLanes=":4_4_0 :4_5_0 :4_6_0 :4_7_0"/>
    <junction id=":4_10_0" type="internal" x="996.76" y="872.49" incLanes=":4_2_0 -190_0 -599_0" intLanes=":4_3_0 :4_7_0"/>
    <junction id=":4_11_0" type="internal" x="984.01" y="892.23" incLanes=":4_8_0 -190_0 5_0" intLanes=":4_0_0 :4_4_0"/>
    <junction id=":576_16_0" type="internal" x="823.65" y="205.72" incLanes=":576_2_0 -654_0" intLanes=":576_5_0 :576_6_0 :576_7_0 :576_8_0 :576_9_0 :576_13_0 :576_14_0"/>
    <junction id=":576_17_0" type="internal" x="824.68" y="208.91" incLanes=":576_3_0 -610_0 -612_0 -654_0" intLanes=":576_4_0 :576_9_0 :576_14_0"/>
    <junction id=":576_18_0" type="internal" x="819.20" y="183.40" incLanes=":576_10_0 577_0" intLanes=":576_0_0 :576_1_0 :576_5_0 :576_6_0 :576_13_0 :576_14_0 :576_15_0"/>
    <junction id=":576_19_0" type="internal" x="813.53" y="165.66" incLanes=":576_11_0 -610_0 -612_0 577_0" intLanes=":576_1_0 :576_6_0 :576_12_0"/>
    <junction id=":579_16_0" type="internal" x="705.32" y="994.20" incLanes=":579_6_0 -779_0" intLanes=":579_1_0 :579_2_0 :579_9_0 :579_10_0 :579_11_0 :579_12_0 :579_13_0"/>
    <junction id=":579_17_0" type="internal" x="708.87" y="1001.74" incLanes=":579_7_0 -767_0 -779_0 580_0" intLanes=":579_2_0 :579_8_0 :579_13_0"/>
    <junction id=":579_18_0" type="internal" x="687.82" y="964.13" incLanes=":579_14_0 -757_0" intLanes=":579_1_0 :579_2_0 :579_3_0 :579_4_0 :579_5_0 :579_9_0 :579_10_0"/>
    <junction id=":579_19_0" type="internal" x="681.54" y="957.79" incLanes=":579_15_0 -757_0 -767_0 580_0" intLanes=":579_0_0 :579_5_0 :579_10_0"/>
    <junction id=":598_9_0" type="internal" x="845.29" y="1055.36" incLanes=":598_5_0 -2069_0 757_0" intLanes=":598_1_0 :598_6_0"/>
    <junction id=":598_10_0" type="internal" x="828.53" y="1059.52" incLanes=":598_7_0 599_0" intLanes=":598_1_0 :598_2_0 :598_3_0 :598_4_0"/>
    <junction id=":598_11_0" type="internal" x="826.70" y="1060.02" incLanes=":598_8_0 -2069_0 599_0" intLanes=":598_0_0 :598_4_0"/>
    <junction id=":609_9_0" type="internal" x="732.15" y="293.01" incLanes=":609_1_0 -794_0" intLanes=":609_4_0 :609_5_0 :609_6_0 :609_7_0"/>
    <junction id=":609_10_0" type="internal" x="733.38" y="292.01" incLanes=":609_2_0 -1400_0 -794_0" intLanes=":609_3_0 :609_7_0"/>
    <junction id=":609_11_0" type="internal" x="715.81" y="305.31" incLanes=":609_8_0 -1400_0 610_0" intLanes=":609_0_0 :609_4_0"/>
    <junction id=":766_16_0" type="internal" x="645.15" y="1178.95" incLanes=":766_2_0 -996_0" intLanes=":766_5_0 :766_6_0 :766_7_0 :766_8_0 :766_9_0 :766_13_0 :766_14_0"/>
    <junction id=":766_17_0" type="internal" x="646.73" y="1179.16" incLanes=":766_3_0 -2253_0 -996_0 767_0" intLanes=":766_4_0 :766_9_0 :766_14_0"/>
    <junction id=":766_18_0" type="internal" x="625.37" y="1174.86" incLanes=":766_10_0 -2241_0" intLanes=":766_0_0 :766_1_0 :766_5_0 :766_6_0 :766_13_0 :766_14_0 :766_15_0"/>
    <junction id=":766_19_0" type="internal" x="619.24" y="1174.78" incLanes=":766_11_0 -2241_0 -2253_0 767_0" intLanes=":766_1_0 :766_6_0 :766_12_0"/>
    <junction id=":778_16_0" type="internal" x="493.83" y="954.28" incLanes=":778_2_0 -805_0" intLanes=":778_5_0 :778_6_0 :778_7_0 :778_8_0 :778_9_0 :778_13_0 :778_14_0"/>
    <junction id=":778_17_0" type="internal" x="494.72" y="959.09" incLanes=":778_3_0 -805_0 -845_0 779_0" intLanes=":778_4_0 :778_9_0 :778_14_0"/>
    <junction id=":778_18_0" type="internal" x="492.80" y="935.99" incLanes=":778_10_0 -813_0" intLanes=":778_0_0 :778_1_0 :778_5_0 :778_6_0 :778_13_0 :778_14_0 :778_15_0"/>
    <junction id=":778_19_0" type="internal" x="492.41" y="933.84" incLanes=":778_11_0 -813_0 -845_0 779_0" intLanes=":778_1_0 :778_6_0 :778_12_0"/>
    <junction id=":793_9_0" type="internal" x="677.02" y="443.81" incLanes=":793_1_0 -890_0" intLanes=":793_4_0 :793_5_0 :793_6_0 :793_7_0"/>
    <junction id=":793_10_0" type="internal" x="677.19" y="441.88" incLanes=":793_2_0 -864_0 -890_0" intLanes=":793_3_0 :793_7_0"/>
    <junction id=":793_11_0" type="internal" x="670.64" y="473.81" incLanes=":793_8_0 -864_0 794_0" intLanes=":793_0_0 :793_4_0"/>
    <junction id=":804_9_0" type="internal" x="469.63" y="866.97" incLanes=":804_1_0 1937_0" intLanes=":804_4_0 :804_5_0 :804_6_0 :804_7_0"/>
    <junction id=":804_10_0" type="internal" x="470.65" y="867.97" incLanes=":804_2_0 1534_0 1937_0" intLanes=":804_3_0 :804_7_0"/>
    <junction id=":804_11_0" type="internal" x="457.29" y="856.00" incLanes=":804_8_0 1534_0 805_0" intLanes=":804_0_0 :804_4_0"/>

    <connection from="-1006" to="-234" fromLane="0" toLane="0" via=":233_6_0" dir="L" state="M"/>
    <connection from="-1006" to="580" fromLane="0" toLane="0" via=":233_7_0" dir="l" state="m"/>
    <connection from="-1006" to="1006" fromLane="0" toLane="0" via=":233_8_0" dir="t" state="m"/>
    <connection from="-1119" to="-890" fromLane="0" toLane="0" via=":889_0_0" dir="l" state="M"/>
    <connection from="-1132" to="-1119" fromLane="0" toLane="0" via=":1005_6_0" dir="s" state="M"/>
    <connection from="-1132" to="-1006" fromLane="0" toLane="0" via=":1005_7_0" dir="l" state="m"/>
    <connection from="-1132" to="1132" fromLane="0" toLane="0" via=":1005_8_0" dir="t" state="m"/>
    <connection from="-122" to="-17" fromLane="0" toLane="0" via=":16_3_0" dir="r" state="m"/>
    <connection from="-122" to="146" fromLane="0" toLane="0" via=":16_4_0" dir="l" state="m"/>
    <connection from="-122" to="122" fromLane="0" toLane="0" via=":16_5_0" dir="t" state="m"/>
    <connection from="-1371" to="-654" fromLane="0" toLane="0" via=":653_1_0" dir="s" state="M"/>
    <connection from="-1382" to="-295" fromLane="0" toLane="0" via=":294_0_0" dir="l" state="M"/>
    <connection from="-1397" to="-864" fromLane="0" toLane="0" via=":863_1_0" dir="l" state="M"/>
    <connection from="-1400" to="-610" fromLane="0" toLane="0" via=":609_3_0" dir="r" state="m"/>
    <connection from="-1400" to="794" fromLane="0" toLane="0" via=":609_4_0" dir="l" state="m"/>
    <connection from="-1400" to="1400" fromLane="0" toLane="0" via=":609_5_0" dir="t" state="m"/>
    <connection from="-1422" to="-1371" fromLane="0" toLane="0" via=":1370_6_0" dir="r" state="M"/>
    <connection from="-1422" to="-1400" fromLane="0" toLane="0" via=":1370_7_0" dir="s" state="M"/>
    <connection from="-1422" to="1422" fromLane="0" toLane="0" via=":1370_8_0" dir="t" state="m"/>
    <connection from="-146" to="122" fromLane="0" toLane="0" via=":16_6_0" dir="r" state="M"/>
    <connection from="-146" to="-17" fromLane="0" toLane="0" via=":16_7_0" dir="s" state="M"/>
    <connection from="-146" to="146" fromLane="0" toLane="0" via=":16_8_0" dir="t" state="m"/>
    <connection from="-1532" to="-845" fromLane="0" toLane="0" via=":844_1_0" dir="s" state="M"/>
    <connection from="-1534" to="1552" fromLane="0" toLane="0" via=":1131_6_0" dir="r" state="M"/>
    <connection from="-1534" to="-1132" fromLane="0" toLane="0" via=":1131_7_0" dir="s" state="M"/>
    <connection from="-1534" to="1534" fromLane="0" toLane="0" via=":1131_8_0" dir="t" state="m"/>
    <connection from="-154" to="178" fromLane="0" toLane="0" via=":121_8_0" dir="R" state="M"/>
    <connection from="-154" to="158" fromLane="0" toLane="0" via=":121_9_0" dir="s" state="M"/>
    <connection from="-154" to="-122" fromLane="0" toLane="0" via=":121_10_0" dir="l" state="m"/>
    <connection from="-154" to="154" fromLane="0" toLane="0" via=":121_11_0" dir="t" state="m"/>
    <connection from="-1552" to="-1132" fromLane="0" toLane="0" via=":1131_3_0" dir="s" state="m"/>
    <connection from="-1552" to="1534" fromLane="0" toLane="0" via=":1131_4_0" dir="l" state="m"/>
    <connection from="-1552" to="1552" fromLane="0" toLane="0" via=":1131_5_0" dir="t" state="m"/>
    <connection from="-1556" to="1560" fromLane="0" toLane="0" via=":1381_6_0" dir="R" state="M"/>
    <connection from="-1556" to="-1382" fromLane="0" toLane="0" via=":1381_7_0" dir="s" state="M"/>
    <connection from="-1556" to="1556" fromLane="0" toLane="0" via=":1381_8_0" dir="t" state="m"/>
    <connection from="-1560" to="-1382" fromLane="0" toLane="0" via=":1381_3_0" dir="r" state="m"/>
    <connection from="-1560" to="1556" fromLane="0" toLane="0" via=":1381_4_0" dir="s" state="m"/>
    <connection from="-1560" to="1560" fromLane="0" toLane="0" via=":1381_5_0" dir="t" state="m"/>
    <connection from="-158" to="-122" fromLane="0" toLane="0" via=":121_0_0" dir="r" state="M"/>
    <connection from="-158" to="154" fromLane="0" toLane="0" via=":121_1_0" dir="s" state="M"/>
    <connection from="-158" to="178" fromLane="0" toLane="0" via=":121_2_0" dir="l" state="m"/>
    <connection from="-158" to="158" fromLane="0" toLane="0" via=":121_3_0" dir="t" state="m"/>
    <connection from="-1594" to="238" fromLane="0" toLane="0" via=":210_6_0" dir="r" state="M"/>
    <connection from="-1594" to="-211" fromLane="0" toLane="0" via=":210_7_0" dir="R" state="M"/>
    <connection from="-1594" to="1594" fromLane="0" toLane="0" via=":210_8_0" dir="t" state="m"/>
    <connection from="-1598" to="1604" fromLane="0" toLane="0" via=":1396_0_0" dir="r" state="m"/>
    <connection from="-1598" to="-1397" fromLane="0" toLane="0" via=":1396_1_0" dir="l" state="m"/>
    <connection from="-1598" to="1598" fromLane="0" toLane="0" via=":1396_2_0" dir="t" state="m"/>
    <connection from="-1604" to="-1397" fromLane="0" toLane="0" via=":1396_6_0" dir="s" state="M"/>
    <connection from="-1604" to="1598" fromLane="0" toLane="0" via=":1396_7_0" dir="l" state="m"/>
    <connection from="-1604" to="1604" fromLane="0" toLane="0" via=":1396_8_0" dir="t" state="m"/>
    <connection from="-17" to="3" fromLane="0" toLane="0" via=":1_0_0" dir="s" state="M"/>
    <connection from="-17" to="5" fromLane="0" toLane="0" via=":1_1_0" dir="l" state="m"/>
    <connection from="-17" to="17" fromLane="0" toLane="0" via=":1_2_0" dir="t" state="m"/>
    <connection from="-1710" to="-1422" fromLane="0" toLane="0" via=":1421_1_0" dir="s" state="M"/>
    <connection from="-178" to="158" fromLane="0" toLane="0" via=":121_4_0" dir="r" state="m"/>
    <connection from="-178" to="-122" fromLane="0" toLane="0" via=":121_5_0" dir="R" state="m"/>
    <connection from="-178" to="154" fromLane="0" toLane="0" via=":121_6_0" dir="s" state="m"/>
    <connection from="-178" to="178" fromLane="0" toLane="0" via=":121_7_0" dir="t" state="m"/>
    <connection from="-180" to="-146" fromLane="0" toLane="0" via=":145_3_0" dir="s" state="m"/>
    <connection from="-180" to="188" fromLane="0" toLane="0" via=":145_4_0" dir="l" state="m"/>
    <connection from="-180" to="180" fromLane="0" toLane="0" via=":145_5_0" dir="t" state="m"/>
    <connection from="-1830" to="-193" fromLane="0" toLane="0" via=":192_0_0" dir="r" state="M"/>
    <connection from="-1830" to="1832" fromLane="0" toLane="0" via=":192_1_0" dir="s" state="M"/>
    <connection from="-1830" to="1830" fromLane="0" toLane="0" via=":192_2_0" dir="t" state="m"/>
    <connection from="-1832" to="1830" fromLane="0" toLane="0" via=":192_3_0" dir="s" state="M"/>
    <connection from="-1832" to="-193" fromLane="0" toLane="0" via=":192_4_0" dir="l" state="m"/>
    <connection from="-1832" to="1832" fromLane="0" toLane="0" via=":192_5_0" dir="t" state="m"/>
    <connection from="-188" to="180" fromLane="0" toLane="0" via=":145_6_0" dir="r" state="M"/>
    <connection from="-188" to="-146" fromLane="0" toLane="0" via=":145_7_0" dir="s" state="M"/>
    <connection from="-188" to="188" fromLane="0" toLane="0" via=":145_8_0" dir="t" state="m"/>
    <connection from="-190" to="-5" fromLane="0" toLane="0" via=":4_3_0" dir="r" state="m"/>
    <connection from="-190" to="599" fromLane="0" toLane="0" via=":4_4_0" dir="l" state="m"/>
    <connection from="-190" to="190" fromLane="0" toLane="0" via=":4_5_0" dir="t" state="m"/>
    <connection from="-193" to="-154" fromLane="0" toLane="0" via=":153_3_0" dir="s" state="M"/>
    <connection from="-193" to="211" fromLane="0" toLane="0" via=":153_4_0" dir="l" state="m"/>
    <connection from="-193" to="193" fromLane="0" toLane="0" via=":153_5_0" dir="t" state="m"/>
    <connection from="-1935" to="-178" fromLane="0" toLane="0" via=":177_0_0" dir="s" state="M"/>
    <connection from="-1937" to="-1598" fromLane="0" toLane="0" via=":1597_0_0" dir="l" state="M"/>
    <connection from="-1948" to="-1710" fromLane="0" toLane="0" via=":1603_6_0" dir="r" state="m"/>
    <connection from="-1948" to="-1604" fromLane="0" toLane="0" via=":1603_7_0" dir="s" state="m"/>
    <connection from="-1948" to="1948" fromLane="0" toLane="0" via=":1603_8_0" dir="t" state="m"/>
    <connection from="-2069" to="-757" fromLane="0" toLane="0" via=":598_0_0" dir="r" state="m"/>
    <connection from="-2069" to="-599" fromLane="0" toLane="0" via=":598_1_0" dir="l" state="m"/>
    <connection from="-2069" to="2069" fromLane="0" toLane="0" via=":598_2_0" dir="t" state="m"/>
    <connection from="-2073" to="-1935" fromLane="0" toLane="0" via=":1829_3_0" dir="r" state="M"/>
    <connection from="-2073" to="-1830" fromLane="0" toLane="0" via=":1829_4_0" dir="s" state="M"/>
    <connection from="-2073" to="2073" fromLane="0" toLane="0" via=":1829_5_0" dir="t" state="m"/>
    <connection from="-211" to="193" fromLane="0" toLane="0" via=":153_6_0" dir="r" state="m"/>
    <connection from="-211" to="-154" fromLane="0" toLane="0" via=":153_7_0" dir="l" state="m"/>
    <connection from="-211" to="211" fromLane="0" toLane="0" via=":153_8_0" dir="t" state="m"/>
    <connection from="-2182" to="2232" fromLane="0" toLane="0" via=":1947_12_0" dir="r" state="M"/>
    <connection from="-2182" to="-1948" fromLane="0" toLane="0" via=":1947_13_0" dir="R" state="M"/>
    <connection from="-2182" to="2186" fromLane="0" toLane="0" via=":1947_14_0" dir="s" state="M"/>
    <connection from="-2182" to="2182" fromLane="0" toLane="0" via=":1947_15_0" dir="t" state="m"/>
    <connection from="-2186" to="2182" fromLane="0" toLane="0" via=":1947_0_0" dir="s" state="M"/>
    <connection from="-2186" to="2232" fromLane="0" toLane="0" via=":1947_1_0" dir="L" state="m"/>
    <connection from="-2186" to="-1948" fromLane="0" toLane="0" via=":1947_2_0" dir="l" state="m"/>
    <connection from="-2186" to="2186" fromLane="0" toLane="0" via=":1947_3_0" dir="t" state="m"/>
    <connection from="-221" to="-180" fromLane="0" toLane="0" via=":179_3_0" dir="r" state="M"/>
    <connection from="-221" to="231" fromLane="0" toLane="0" via=":179_4_0" dir="s" state="M"/>
    <connection from="-221" to="221" fromLane="0" toLane="0" via=":179_5_0" dir="t" state="m"/>
    <connection from="-2232" to="-1948" fromLane="0" toLane="0" via=":1947_8_0" dir="r" state="m"/>
    <connection from="-2232" to="2186" fromLane="0" toLane="0" via=":1947_9_0" dir="R" state="m"/>
    <connection from="-2232" to="2182" fromLane="0" toLane="0" via=":1947_10_0" dir="l" state="m"/>
    <connection from="-2232" to="2232" fromLane="0" toLane="0" via=":1947_11_0" dir="t" state="m"/>
    <connection from="-2241" to="2253" fromLane="0" toLane="0" via=":766_0_0" dir="r" state="M"/>
    <connection from="-2241" to="996" fromLane="0" toLane="0" via=":766_1_0" dir="s" state="M"/>
    <connection from="-2241" to="-767" fromLane="0" toLane="0" via=":766_2_0" dir="l" state="m"/>
    <connection from="-2241" to="2241" fromLane="0" toLane="0" via=":766_3_0" dir="t" state="m"/>
    <connection from="-2253" to="996" fromLane="0" toLane="0" via=":766_12_0" dir="r" state="m"/>
    <connection from="-2253" to="-767" fromLane="0" toLane="0" via=":766_13_0" dir="s" state="m"/>
    <connection from="-2253" to="2241" fromLane="0" toLane="0" via=":766_14_0" dir="l" state="m"/>
    <connection from="-2253" to="2253" fromLane="0" toLane="0" via=":766_15_0" dir="t" state="m"/>
    <connection from="-2271" to="2277" fromLane="0" toLane="0" via=":2068_0_0" dir="r" state="M"/>
    <connection from="-2271" to="-2069" fromLane="0" toLane="0" via=":2068_1_0" dir="s" state="M"/>
    <connection from="-2271" to="2271" fromLane="0" toLane="0" via=":2068_2_0" dir="t" state="m"/>
    <connection from="-2277" to="-2069" fromLane="0" toLane="0" via=":2068_6_0" dir="r" state="m"/>
    <connection from="-2277" to="2271" fromLane="0" toLane="0" via=":2068_7_0" dir="l" state="m"/>
    <connection from="-2277" to="2277" fromLane="0" toLane="0" via=":2068_8_0" dir="t" state="m"/>
    <connection from="-231" to="221" fromLane="0" toLane="0" via=":179_6_0" dir="s" state="M"/>
    <connection from="-231" to="-180" fromLane="0" toLane="0" via=":179_7_0" dir="l" state="m"/>
    <connection from="-231" to="231" fromLane="0" toLane="0" via=":179_8_0" dir="t" state="m"/>
    <connection from="-232" to="-188" fromLane="0" toLane="0" via=":187_8_0" dir="r" state="m"/>
    <connection from="-232" to="-190" fromLane="0" toLane="0" via=":187_9_0" dir="L" state="m"/>
    <connection from="-232" to="234" fromLane="0" toLane="0" via=":187_10_0" dir="l" state="m"/>
    <connection from="-232" to="232" fromLane="0" toLane="0" via=":187_11_0" dir="t" state="m"/>
    <connection from="-234" to="232" fromLane="0" toLane="0" via=":187_12_0" dir="r" state="M"/>
    <connection from="-234" to="-188" fromLane="0" toLane="0" via=":187_13_0" dir="s" state="M"/>
    <connection from="-234" to="-190" fromLane="0" toLane="0" via=":187_14_0" dir="l" state="m"/>
    <connection from="-234" to="234" fromLane="0" toLane="0" via=":187_15_0" dir="t" state="m"/>
    <connection from="-238" to="-211" fromLane="0" toLane="0" via=":210_3_0" dir="r" state="m"/>
    <connection from="-238" to="1594" fromLane="0" toLane="0" via=":210_4_0" dir="l" state="m"/>
    <connection from="-238" to="238" fromLane="0" toLane="0" via=":210_5_0" dir="t" state="m"/>
    <connection from="-264" to="569" fromLane="0" toLane="0" via=":2_0_0" dir="s" state="M"/>
    <connection from="-264" to="-3" fromLane="0" toLane="0" via=":2_1_0" dir="L" state="m"/>
    <connection from="-264" to="264" fromLane="0" toLane="0" via=":2_2_0" dir="t" state="m"/>
    <connection from="-275" to="-264" fromLane="0" toLane="0" via=":263_12_0" dir="r" state="m"/>
    <connection from="-275" to="327" fromLane="0" toLane="0" via=":263_13_0" dir="s" state="m"/>
    <connection from="-275" to="295" fromLane="0" toLane="0" via=":263_14_0" dir="l" state="m"/>
    <connection from="-275" to="275" fromLane="0" toLane="0" via=":263_15_0" dir="t" state="m"/>
    <connection from="-295" to="275" fromLane="0" toLane="0" via=":263_0_0" dir="r" state="m"/>
    <connection from="-295" to="-264" fromLane="0" toLane="0" via=":263_1_0" dir="R" state="m"/>
    <connection from="-295" to="327" fromLane="0" toLane="0" via=":263_2_0" dir="l" state="m"/>
    <connection from="-295" to="295" fromLane="0" toLane="0" via=":263_3_0" dir="t" state="m"/>
    <connection from="-3" to="5" fromLane="0" toLane="0" via=":1_6_0" dir="r" state="M"/>
    <connection from="-3" to="17" fromLane="0" toLane="0" via=":1_7_0" dir="s" state="M"/>
    <connection from="-3" to="3" fromLane="0" toLane="0" via=":1_8_0" dir="t" state="m"/>
    <connection from="-327" to="295" fromLane="0" toLane="0" via=":263_4_0" dir="r" state="M"/>
    <connection from="-327" to="275" fromLane="0" toLane="0" via=":263_5_0" dir="R" state="M"/>
    <connection from="-327" to="-264" fromLane="0" toLane="0" via=":263_6_0" dir="s" state="M"/>
    <connection from="-327" to="327" fromLane="0" toLane="0" via=":263_7_0" dir="t" state="m"/>
    <connection from="-440" to="-327" fromLane="0" toLane="0" via=":326_1_0" dir="s" state="M"/>
    <connection from="-5" to="17" fromLane="0" toLane="0" via=":1_3_0" dir="r" state="m"/>
    <connection from="-5" to="3" fromLane="0" toLane="0" via=":1_4_0" dir="l" state="m"/>
    <connection from="-5" to="5" fromLane="0" toLane="0" via=":1_5_0" dir="t" state="m"/>
    <connection from="-569" to="-3" fromLane="0" toLane="0" via=":2_6_0" dir="r" state="M"/>
    <connection from="-569" to="264" fromLane="0" toLane="0" via=":2_7_0" dir="s" state="M"/>
    <connection from="-569" to="569" fromLane="0" toLane="0" via=":2_8_0" dir="t" state="m"/>
    <connection from="-577" to="-238" fromLane="0" toLane="0" via=":220_3_0" dir="s" state="M"/>
    <connection from="-577" to="-221" fromLane="0" toLane="0" via=":220_4_0" dir="l" state="m"/>
    <connection from="-577" to="577" fromLane="0" toLane="0" via=":220_5_0" dir="t" state="m"/>
    <connection from="-580" to="1006" fromLane="0" toLane="0" via=":233_0_0" dir="r" state="m"/>
    <connection from="-580" to="-234" fromLane="0" toLane="0" via=":233_1_0" dir="l" state="m"/>
    <connection from="-580" to="580" fromLane="0" toLane="0" via=":233_2_0" dir="t" state="m"/>
    <connection from="-599" to="190" fromLane="0" toLane="0" via=":4_6_0" dir="r" state="M"/>
    <connection from="-599" to="-5" fromLane="0" toLane="0" via=":4_7_0" dir="s" state="M"/>
    <connection from="-599" to="599" fromLane="0" toLane="0" via=":4_8_0" dir="t" state="m"/>
    <connection from="-610" to="654" fromLane="0" toLane="0" via=":576_12_0" dir="R" state="m"/>
    <connection from="-610" to="612" fromLane="0" toLane="0" via=":576_13_0" dir="s" state="m"/>
    <connection from="-610" to="-577" fromLane="0" toLane="0" via=":576_14_0" dir="l" state="m"/>
    <connection from="-610" to="610" fromLane="0" toLane="0" via=":576_15_0" dir="t" state="m"/>
    <connection from="-612" to="-577" fromLane="0" toLane="0" via=":576_4_0" dir="R" state="m"/>
    <connection from="-612" to="610" fromLane="0" toLane="0" via=":576_5_0" dir="s" state="m"/>
    <connection from="-612" to="654" fromLane="0" toLane="0" via=":576_6_0" dir="l" state="m"/>
    <connection from="-612" to="612" fromLane="0" toLane="0" via=":576_7_0" dir="t" state="m"/>
    <connection from="-654" to="612" fromLane="0" toLane="0" via=":576_8_0" dir="r" state="M"/>
    <connection from="-654" to="-577" fromLane="0" toLane="0" via=":576_9_0" dir="s" state="M"/>
    <connection from="-654" to="610" fromLane="0" toLane="0" via=":576_10_0" dir="L" state="m"/>
    <connection from="-654" to="654" fromLane="0" toLane="0" via=":576_11_0" dir="t" state="m"/>
    <connection from="-757" to="767" fromLane="0" toLane="0" via=":579_4_0" dir="r" state="M"/>
    <connection from="-757" to="779" fromLane="0" toLane="0" via=":579_5_0" dir="s" state="M"/>
    <connection from="-757" to="-580" fromLane="0" toLane="0" via=":579_6_0" dir="l" state="m"/>
    <connection from="-757" to="757" fromLane="0" toLane="0" via=":579_7_0" dir="t" state="m"/>
    <connection from="-767" to="779" fromLane="0" toLane="0" via=":579_0_0" dir="r" state="m"/>
    <connection from="-767" to="-580" fromLane="0" toLane="0" via=":579_1_0" dir="L" state="m"/>
    <connection from="-767" to="757" fromLane="0" toLane="0" via=":579_2_0" dir="l" state="m"/>
    <connection from="-767" to="767" fromLane="0" toLane="0" via=":579_3_0" dir="t" state="m"/>
    <connection from="-779" to="-580" fromLane="0" toLane="0" via=":579_12_0" dir="r" state="M"/>
    <connection from="-779" to="757" fromLane="0" toLane="0" via=":579_13_0" dir="s" state="M"/>
    <connection from="-779" to="767" fromLane="0" toLane="0" via=":579_14_0" dir="l" state="m"/>
    <connection from="-779" to="779" fromLane="0" toLane="0" via=":579_15_0" dir="t" state="m"/>
    <connection from="-794" to="1400" fromLane="0" toLane="0" via=":609_6_0" dir="r" state="M"/>
    <connection from="-794" to="-610" fromLane="0" toLane="0" via=":609_7_0" dir="s" state="M"/>
    <connection from="-794" to="794" fromLane="0" toLane="0" via=":609_8_0" dir="t" state="m"/>
    <connection from="-805" to="-779" fromLane="0" toLane="0" via=":778_8_0" dir="r" state="M"/>
    <connection from="-805" to="813" fromLane="0" toLane="0" via=":778_9_0" dir="s" state="M"/>
    <connection from="-805" to="845" fromLane="0" toLane="0" via=":778_10_0" dir="l" state="m"/>
    <connection from="-805" to="805" fromLane="0" toLane="0" via=":778_11_0" dir="t" state="m"/>
    <connection from="-813" to="845" fromLane="0" toLane="0" via=":778_0_0" dir="r" state="M"/>
    <connection from="-813" to="805" fromLane="0" toLane="0" via=":778_1_0" dir="s" state="M"/>
    <connection from="-813" to="-779" fromLane="0" toLane="0" via=":778_2_0" dir="l" state="m"/>
    <connection from="-813" to="813" fromLane="0" toLane="0" via=":778_3_0" dir="t" state="m"/>
    <connection from="-845" to="805" fromLane="0" toLane="0" via=":778_12_0" dir="r" state="m"/>
    <connection from="-845" to="-779" fromLane="0" toLane="0" via=":778_13_0" dir="R" state="m"/>
    <connection from="-845" to="813" fromLane="0" toLane="0" via=":778_14_0" dir="l" state="m"/>
    <connection from="-845" to="845" fromLane="0" toLane="0" via=":778_15_0" dir="t" state="m"/>
    <connection from="-864" to="-794" fromLane="0" toLane="0" via=":793_3_0" dir="r" state="m"/>
    <connection from="-864" to="890" fromLane="0" toLane="0" via=":793_4_0" dir="l" state="m"/>
    <connection from="-864" to="864" fromLane="0" toLane="0" via=":793_5_0" dir="t" state="m"/>
    <connection from="-890" to="864" fromLane="0" toLane="0" via=":793_6_0" dir="r" state="M"/>
    <connection from="-890" to="-794" fromLane="0" toLane="0" via=":793_7_0" dir="s" state="M"/>
    <connection from="-890" to="890" fromLane="0" toLane="0" via=":793_8_0" dir="t" state="m"/>
    <connection from="-996" to="-767" fromLane="0" toLane="0" via=":766_8_0" dir="r" state="M"/>
    <connection from="-996" to="2241" fromLane="0" toLane="0" via=":766_9_0" dir="s" state="M"/>
    <connection from="-996" to="2253" fromLane="0" toLane="0" via=":766_10_0" dir="l" state="m"/>
    <connection from="-996" to="996" fromLane="0" toLane="0" via=":766_11_0" dir="t" state="m"/>
    <connection from="1006" to="1132" fromLane="0" toLane="0" via=":1005_0_0" dir="r" state="m"/>
    <connection from="1006" to="-1119" fromLane="0" toLane="0" via=":1005_1_0" dir="s" state="m"/>
    <connection from="1006" to="-1006" fromLane="0" toLane="0" via=":1005_2_0" dir="t" state="m"/>
    <connection from="1119" to="-1006" fromLane="0" toLane="0" via=":1005_3_0" dir="R" state="M"/>
    <connection from="1119" to="1132" fromLane="0" toLane="0" via=":1005_4_0" dir="s" state="M"/>
    <connection from="1119" to="-1119" fromLane="0" toLane="0" via=":1005_5_0" dir="t" state="m"/>
    <connection from="1132" to="1534" fromLane="0" toLane="0" via=":1131_0_0" dir="s" state="M"/>
    <connection from="1132" to="1552" fromLane="0" toLane="0" via=":1131_1_0" dir="L" state="m"/>
    <connection from="1132" to="-1132" fromLane="0" toLane="0" via=":1131_2_0" dir="t" state="m"/>
    <connection from="122" to="154" fromLane="0" toLane="0" via=":121_12_0" dir="r" state="m"/>
    <connection from="122" to="178" fromLane="0" toLane="0" via=":121_13_0" dir="L" state="m"/>
    <connection from="122" to="158" fromLane="0" toLane="0" via=":121_14_0" dir="l" state="m"/>
    <connection from="122" to="-122" fromLane="0" toLane="0" via=":121_15_0" dir="t" state="m"/>
    <connection from="1371" to="-1400" fromLane="0" toLane="0" via=":1370_3_0" dir="r" state="m"/>
    <connection from="1371" to="1422" fromLane="0" toLane="0" via=":1370_4_0" dir="l" state="m"/>
    <connection from="1371" to="-1371" fromLane="0" toLane="0" via=":1370_5_0" dir="t" state="m"/>
    <connection from="1382" to="1556" fromLane="0" toLane="0" via=":1381_0_0" dir="s" state="M"/>
    <connection from="1382" to="1560" fromLane="0" toLane="0" via=":1381_1_0" dir="l" state="m"/>
    <connection from="1382" to="-1382" fromLane="0" toLane="0" via=":1381_2_0" dir="t" state="m"/>
    <connection from="1397" to="1598" fromLane="0" toLane="0" via=":1396_3_0" dir="r" state="M"/>
    <connection from="1397" to="1604" fromLane="0" toLane="0" via=":1396_4_0" dir="s" state="M"/>
    <connection from="1397" to="-1397" fromLane="0" toLane="0" via=":1396_5_0" dir="t" state="m"/>
    <connection from="1400" to="1422" fromLane="0" toLane="0" via=":1370_0_0" dir="s" state="M"/>
    <connection from="1400" to="-1371" fromLane="0" toLane="0" via=":1370_1_0" dir="l" state="m"/>
    <connection from="1400" to="-1400" fromLane="0" toLane="0" via=":1370_2_0" dir="t" state="m"/>
    <connection from="1422" to="1710" fromLane="0" toLane="0" via=":1421_0_0" dir="s" state="M"/>
    <connection from="146" to="188" fromLane="0" toLane="0" via=":145_0_0" dir="s" state="M"/>
    <connection from="146" to="180" fromLane="0" toLane="0" via=":145_1_0" dir="L" state="m"/>
    <connection from="146" to="-146" fromLane="0" toLane="0" via=":145_2_0" dir="t" state="m"/>
    <connection from="1532" to="-1532" fromLane="0" toLane="0" via=":1531_0_0" dir="t" state="M"/>
    <connection from="1534" to="-805" fromLane="0" toLane="0" via=":804_3_0" dir="r" state="m"/>
    <connection from="1534" to="-1937" fromLane="0" toLane="0" via=":804_4_0" dir="l" state="m"/>
    <connection from="1534" to="-1534" fromLane="0" toLane="0" via=":804_5_0" dir="t" state="m"/>
    <connection from="154" to="211" fromLane="0" toLane="0" via=":153_0_0" dir="r" state="M"/>
    <connection from="154" to="193" fromLane="0" toLane="0" via=":153_1_0" dir="s" state="M"/>
    <connection from="154" to="-154" fromLane="0" toLane="0" via=":153_2_0" dir="t" state="m"/>
    <connection from="1552" to="-1552" fromLane="0" toLane="0" via=":1551_0_0" dir="t" state="M"/>
    <connection from="1556" to="-1556" fromLane="0" toLane="0" via=":1555_0_0" dir="t" state="M"/>
    <connection from="1560" to="-1560" fromLane="0" toLane="0" via=":1559_0_0" dir="t" state="M"/>
    <connection from="158" to="-440" fromLane="0" toLane="0" via=":157_0_0" dir="l" state="M"/>
    <connection from="1594" to="-1594" fromLane="0" toLane="0" via=":1593_0_0" dir="t" state="M"/>
    <connection from="1598" to="1937" fromLane="0" toLane="0" via=":1597_1_0" dir="r" state="M"/>
    <connection from="1604" to="1948" fromLane="0" toLane="0" via=":1603_0_0" dir="R" state="M"/>
    <connection from="1604" to="-1710" fromLane="0" toLane="0" via=":1603_1_0" dir="s" state="M"/>
    <connection from="1604" to="-1604" fromLane="0" toLane="0" via=":1603_2_0" dir="t" state="m"/>
    <connection from="17" to="146" fromLane="0" toLane="0" via=":16_0_0" dir="s" state="M"/>
    <connection from="17" to="122" fromLane="0" toLane="0" via=":16_1_0" dir="l" state="m"/>
    <connection from="17" to="-17" fromLane="0" toLane="0" via=":16_2_0" dir="t" state="m"/>
    <connection from="1710" to="-1604" fromLane="0" toLane="0" via=":1603_3_0" dir="s" state="M"/>
    <connection from="1710" to="1948" fromLane="0" toLane="0" via=":1603_4_0" dir="l" state="m"/>
    <connection from="1710" to="-1710" fromLane="0" toLane="0" via=":1603_5_0" dir="t" state="m"/>
    <connection from="178" to="1935" fromLane="0" toLane="0" via=":177_1_0" dir="s" state="M"/>
    <connection from="180" to="231" fromLane="0" toLane="0" via=":179_0_0" dir="r" state="m"/>
    <connection from="180" to="221" fromLane="0" toLane="0" via=":179_1_0" dir="l" state="m"/>
    <connection from="180" to="-180" fromLane="0" toLane="0" via=":179_2_0" dir="t" state="m"/>
    <connection from="1830" to="2073" fromLane="0" toLane="0" via=":1829_6_0" dir="s" state="M"/>
    <connection from="1830" to="-1935" fromLane="0" toLane="0" via=":1829_7_0" dir="l" state="m"/>
    <connection from="1830" to="-1830" fromLane="0" toLane="0" via=":1829_8_0" dir="t" state="m"/>
    <connection from="1832" to="-1832" fromLane="0" toLane="0" via=":1831_0_0" dir="t" state="M"/>
    <connection from="188" to="-190" fromLane="0" toLane="0" via=":187_4_0" dir="R" state="M"/>
    <connection from="188" to="234" fromLane="0" toLane="0" via=":187_5_0" dir="s" state="M"/>
    <connection from="188" to="232" fromLane="0" toLane="0" via=":187_6_0" dir="l" state="m"/>
    <connection from="188" to="-188" fromLane="0" toLane="0" via=":187_7_0" dir="t" state="m"/>
    <connection from="190" to="234" fromLane="0" toLane="0" via=":187_0_0" dir="r" state="m"/>
    <connection from="190" to="232" fromLane="0" toLane="0" via=":187_1_0" dir="R" state="m"/>
    <connection from="190" to="-188" fromLane="0" toLane="0" via=":187_2_0" dir="s" state="m"/>
    <connection from="190" to="-190" fromLane="0" toLane="0" via=":187_3_0" dir="t" state="m"/>
    <connection from="193" to="1832" fromLane="0" toLane="0" via=":192_6_0" dir="r" state="m"/>
    <connection from="193" to="1830" fromLane="0" toLane="0" via=":192_7_0" dir="l" state="m"/>
    <connection from="193" to="-193" fromLane="0" toLane="0" via=":192_8_0" dir="t" state="m"/>
    <connection from="1935" to="-1830" fromLane="0" toLane="0" via=":1829_0_0" dir="r" state="m"/>
    <connection from="1935" to="2073" fromLane="0" toLane="0" via=":1829_1_0" dir="l" state="m"/>
    <connection from="1935" to="-1935" fromLane="0" toLane="0" via=":1829_2_0" dir="t" state="m"/>
    <connection from="1937" to="-1534" fromLane="0" toLane="0" via=":804_6_0" dir="r" state="M"/>
    <connection from="1937" to="-805" fromLane="0" toLane="0" via=":804_7_0" dir="s" state="M"/>
    <connection from="1937" to="-1937" fromLane="0" toLane="0" via=":804_8_0" dir="t" state="m"/>
    <connection from="1948" to="2186" fromLane="0" toLane="0" via=":1947_4_0" dir="r" state="m"/>
    <connection from="1948" to="2182" fromLane="0" toLane="0" via=":1947_5_0" dir="L" state="m"/>
    <connection from="1948" to="2232" fromLane="0" toLane="0" via=":1947_6_0" dir="l" state="m"/>
    <connection from="1948" to="-1948" fromLane="0" toLane="0" via=":1947_7_0" dir="t" state="m"/>
    <connection from="2069" to="2271" fromLane="0" toLane="0" via=":2068_3_0" dir="s" state="M"/>
    <connection from="2069" to="2277" fromLane="0" toLane="0" via=":2068_4_0" dir="l" state="m"/>
    <connection from="2069" to="-2069" fromLane="0" toLane="0" via=":2068_5_0" dir="t" state="m"/>
    <connection from="2073" to="-2073" fromLane="0" toLane="0" via=":2072_0_0" dir="t" state="M"/>
    <connection from="211" to="1594" fromLane="0" toLane="0" via=":210_0_0" dir="L" state="M"/>
    <connection from="211" to="238" fromLane="0" toLane="0" via=":210_1_0" dir="l" state="m"/>
    <connection from="211" to="-211" fromLane="0" toLane="0" via=":210_2_0" dir="t" state="m"/>
    <connection from="2182" to="-2182" fromLane="0" toLane="0" via=":2181_0_0" dir="t" state="M"/>
    <connection from="2186" to="-2186" fromLane="0" toLane="0" via=":2185_0_0" dir="t" state="M"/>
    <connection from="221" to="577" fromLane="0" toLane="0" via=":220_6_0" dir="r" state="m"/>
    <connection from="221" to="-238" fromLane="0" toLane="0" via=":220_7_0" dir="l" state="m"/>
    <connection from="221" to="-221" fromLane="0" toLane="0" via=":220_8_0" dir="t" state="m"/>
    <connection from="2232" to="-2232" fromLane="0" toLane="0" via=":2231_0_0" dir="t" state="M"/>
    <connection from="2241" to="-2241" fromLane="0" toLane="0" via=":2240_0_0" dir="t" state="M"/>
    <connection from="2253" to="-2253" fromLane="0" toLane="0" via=":2252_0_0" dir="t" state="M"/>
    <connection from="2271" to="-2271" fromLane="0" toLane="0" via=":2270_0_0" dir="t" state="M"/>
    <connection from="2277" to="-2277" fromLane="0" toLane="0" via=":2276_0_0" dir="t" state="M"/>
    <connection from="231" to="-232" fromLane="0" toLane="0" via=":230_1_0" dir="s" state="M"/>
    <connection from="232" to="-231" fromLane="0" toLane="0" via=":230_0_0" dir="s" state="M"/>
    <connection from="234" to="580" fromLane="0" toLane="0" via=":233_3_0" dir="r" state="M"/>
    <connection from="234" to="1006" fromLane="0" toLane="0" via=":233_4_0" dir="R" state="M"/>
    <connection from="234" to="-234" fromLane="0" toLane="0" via=":233_5_0" dir="t" state="m"/>
    <connection from="238" to="-221" fromLane="0" toLane="0" via=":220_0_0" dir="r" state="M"/>
    <connection from="238" to="577" fromLane="0" toLane="0" via=":220_1_0" dir="s" state="M"/>
    <connection from="238" to="-238" fromLane="0" toLane="0" via=":220_2_0" dir="t" state="m"/>
    <connection from="264" to="327" fromLane="0" toLane="0" via=":263_8_0" dir="s" state="M"/>
    <connection from="264" to="295" fromLane="0" toLane="0" via=":263_9_0" dir="L" state="m"/>
    <connection from="264" to="275" fromLane="0" toLane="0" via=":263_10_0" dir="l" state="m"/>
    <connection from="264" to="-264" fromLane="0" toLane="0" via=":263_11_0" dir="t" state="m"/>
    <connection from="275" to="-275" fromLane="0" toLane="0" via=":274_0_0" dir="t" state="M"/>
    <connection from="295" to="1382" fromLane="0" toLane="0" via=":294_1_0" dir="r" state="M"/>
    <connection from="3" to="264" fromLane="0" toLane="0" via=":2_3_0" dir="s" state="m"/>
    <connection from="3" to="569" fromLane="0" toLane="0" via=":2_4_0" dir="l" state="m"/>
    <connection from="3" to="-3" fromLane="0" toLane="0" via=":2_5_0" dir="t" state="m"/>
    <connection from="327" to="440" fromLane="0" toLane="0" via=":326_0_0" dir="s" state="M"/>
    <connection from="440" to="-158" fromLane="0" toLane="0" via=":157_1_0" dir="r" state="M"/>
    <connection from="5" to="599" fromLane="0" toLane="0" via=":4_0_0" dir="s" state="M"/>
    <connection from="5" to="190" fromLane="0" toLane="0" via=":4_1_0" dir="l" state="m"/>
    <connection from="5" to="-5" fromLane="0" toLane="0" via=":4_2_0" dir="t" state="m"/>
    <connection from="569" to="-569" fromLane="0" toLane="0" via=":568_0_0" dir="t" state="M"/>
    <connection from="577" to="610" fromLane="0" toLane="0" via=":576_0_0" dir="r" state="M"/>
    <connection from="577" to="654" fromLane="0" toLane="0" via=":576_1_0" dir="s" state="M"/>
    <connection from="577" to="612" fromLane="0" toLane="0" via=":576_2_0" dir="L" state="m"/>
    <connection from="577" to="-577" fromLane="0" toLane="0" via=":576_3_0" dir="t" state="m"/>
    <connection from="580" to="757" fromLane="0" toLane="0" via=":579_8_0" dir="r" state="m"/>
    <connection from="580" to="767" fromLane="0" toLane="0" via=":579_9_0" dir="R" state="m"/>
    <connection from="580" to="779" fromLane="0" toLane="0" via=":579_10_0" dir="l" state="m"/>
    <connection from="580" to="-580" fromLane="0" toLane="0" via=":579_11_0" dir="t" state="m"/>
    <connection from="599" to="2069" fromLane="0" toLane="0" via=":598_3_0" dir="r" state="M"/>
    <connection from="599" to="-757" fromLane="0" toLane="0" via=":598_4_0" dir="s" state="M"/>
    <connection from="599" to="-599" fromLane="0" toLane="0" via=":598_5_0" dir="t" state="m"/>
    <connection from="610" to="794" fromLane="0" toLane="0" via=":609_0_0" dir="s" state="M"/>
    <connection from="610" to="1400" fromLane="0" toLane="0" via=":609_1_0" dir="l" state="m"/>
    <connection from="610" to="-610" fromLane="0" toLane="0" via=":609_2_0" dir="t" state="m"/>
    <connection from="612" to="-612" fromLane="0" toLane="0" via=":611_0_0" dir="t" state="M"/>
    <connection from="654" to="1371" fromLane="0" toLane="0" via=":653_0_0" dir="s" state="M"/>
    <connection from="757" to="-599" fromLane="0" toLane="0" via=":598_6_0" dir="s" state="M"/>
    <connection from="757" to="2069" fromLane="0" toLane="0" via=":598_7_0" dir="l" state="m"/>
    <connection from="757" to="-757" fromLane="0" toLane="0" via=":598_8_0" dir="t" state="m"/>
    <connection from="767" to="2241" fromLane="0" toLane="0" via=":766_4_0" dir="r" state="m"/>
    <connection from="767" to="2253" fromLane="0" toLane="0" via=":766_5_0" dir="s" state="m"/>
    <connection from="767" to="996" fromLane="0" toLane="0" via=":766_6_0" dir="l" state="m"/>
    <connection from="767" to="-767" fromLane="0" toLane="0" via=":766_7_0" dir="t" state="m"/>
    <connection from="779" to="813" fromLane="0" toLane="0" via=":778_4_0" dir="r" state="m"/>
    <connection from="779" to="845" fromLane="0" toLane="0" via=":778_5_0" dir="L" state="m"/>
    <connection from="779" to="805" fromLane="0" toLane="0" via=":778_6_0" dir="l" state="m"/>
    <connection from="779" to="-779" fromLane="0" toLane="0" via=":778_7_0" dir="t" state="m"/>
    <connection from="794" to="890" fromLane="0" toLane="0" via=":793_0_0" dir="s" state="M"/>
    <connection from="794" to="864" fromLane="0" toLane="0" via=":793_1_0" dir="l" state="m"/>
    <connection from="794" to="-794" fromLane="0" toLane="0" via=":793_2_0" dir="t" state="m"/>
    <connection from="805" to="-1937" fromLane="0" toLane="0" via=":804_0_0" dir="s" state="M"/>
    <connection from="805" to="-1534" fromLane="0" toLane="0" via=":804_1_0" dir="l" state="m"/>
    <connection from="805" to="-805" fromLane="0" toLane="0" via=":804_2_0" dir="t" state="m"/>
    <connection from="813" to="-996" fromLane="0" toLane="0" via=":812_1_0" dir="r" state="M"/>
    <connection from="845" to="1532" fromLane="0" toLane="0" via=":844_0_0" dir="s" state="M"/>
    <connection from="864" to="1397" fromLane="0" toLane="0" via=":863_0_0" dir="r" state="M"/>
    <connection from="890" to="1119" fromLane="0" toLane="0" via=":889_1_0" dir="r" state="M"/>
    <connection from="996" to="-813" fromLane="0" toLane="0" via=":812_0_0" dir="l" state="M"/>

    <connection from=":1_0" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_1" to="5" fromLane="0" toLane="0" via=":1_9_0" dir="l" state="m"/>
    <connection from=":1_9" to="5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_2" to="17" fromLane="0" toLane="0" via=":1_10_0" dir="t" state="m"/>
    <connection from=":1_10" to="17" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1_3" to="17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_4" to="3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_5" to="5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1_6" to="5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_7" to="17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_8" to="3" fromLane="0" toLane="0" via=":1_11_0" dir="t" state="m"/>
    <connection from=":1_11" to="3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1005_0" to="1132" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1005_1" to="-1119" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1005_2" to="-1006" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1005_3" to="-1006" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1005_4" to="1132" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1005_5" to="-1119" fromLane="0" toLane="0" via=":1005_9_0" dir="t" state="m"/>
    <connection from=":1005_9" to="-1119" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1005_6" to="-1119" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1005_7" to="-1006" fromLane="0" toLane="0" via=":1005_10_0" dir="l" state="m"/>
    <connection from=":1005_10" to="-1006" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1005_8" to="1132" fromLane="0" toLane="0" via=":1005_11_0" dir="t" state="m"/>
    <connection from=":1005_11" to="1132" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1131_0" to="1534" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1131_1" to="1552" fromLane="0" toLane="0" via=":1131_9_0" dir="L" state="m"/>
    <connection from=":1131_9" to="1552" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1131_2" to="-1132" fromLane="0" toLane="0" via=":1131_10_0" dir="t" state="m"/>
    <connection from=":1131_10" to="-1132" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1131_3" to="-1132" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1131_4" to="1534" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1131_5" to="1552" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1131_6" to="1552" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1131_7" to="-1132" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1131_8" to="1534" fromLane="0" toLane="0" via=":1131_11_0" dir="t" state="m"/>
    <connection from=":1131_11" to="1534" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":121_0" to="-122" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":121_1" to="154" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_2" to="178" fromLane="0" toLane="0" via=":121_16_0" dir="l" state="m"/>
    <connection from=":121_16" to="178" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":121_3" to="158" fromLane="0" toLane="0" via=":121_17_0" dir="t" state="m"/>
    <connection from=":121_17" to="158" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":121_4" to="158" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":121_5" to="-122" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":121_6" to="154" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_7" to="178" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":121_8" to="178" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":121_9" to="158" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_10" to="-122" fromLane="0" toLane="0" via=":121_18_0" dir="l" state="m"/>
    <connection from=":121_18" to="-122" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":121_11" to="154" fromLane="0" toLane="0" via=":121_19_0" dir="t" state="m"/>
    <connection from=":121_19" to="154" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":121_12" to="154" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":121_13" to="178" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":121_14" to="158" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":121_15" to="-122" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1370_0" to="1422" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370_1" to="-1371" fromLane="0" toLane="0" via=":1370_9_0" dir="l" state="m"/>
    <connection from=":1370_9" to="-1371" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1370_2" to="-1400" fromLane="0" toLane="0" via=":1370_10_0" dir="t" state="m"/>
    <connection from=":1370_10" to="-1400" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1370_3" to="-1400" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1370_4" to="1422" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1370_5" to="-1371" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1370_6" to="-1371" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1370_7" to="-1400" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370_8" to="1422" fromLane="0" toLane="0" via=":1370_11_0" dir="t" state="m"/>
    <connection from=":1370_11" to="1422" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1381_0" to="1556" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1381_1" to="1560" fromLane="0" toLane="0" via=":1381_9_0" dir="l" state="m"/>
    <connection from=":1381_9" to="1560" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1381_2" to="-1382" fromLane="0" toLane="0" via=":1381_10_0" dir="t" state="m"/>
    <connection from=":1381_10" to="-1382" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1381_3" to="-1382" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1381_4" to="1556" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1381_5" to="1560" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1381_6" to="1560" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1381_7" to="-1382" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1381_8" to="1556" fromLane="0" toLane="0" via=":1381_11_0" dir="t" state="m"/>
    <connection from=":1381_11" to="1556" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1396_0" to="1604" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1396_1" to="-1397" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1396_2" to="1598" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1396_3" to="1598" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1396_4" to="1604" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1396_5" to="-1397" fromLane="0" toLane="0" via=":1396_9_0" dir="t" state="m"/>
    <connection from=":1396_9" to="-1397" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1396_6" to="-1397" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1396_7" to="1598" fromLane="0" toLane="0" via=":1396_10_0" dir="l" state="m"/>
    <connection from=":1396_10" to="1598" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1396_8" to="1604" fromLane="0" toLane="0" via=":1396_11_0" dir="t" state="m"/>
    <connection from=":1396_11" to="1604" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1421_0" to="1710" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1421_1" to="-1422" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145_0" to="188" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145_1" to="180" fromLane="0" toLane="0" via=":145_9_0" dir="L" state="m"/>
    <connection from=":145_9" to="180" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":145_2" to="-146" fromLane="0" toLane="0" via=":145_10_0" dir="t" state="m"/>
    <connection from=":145_10" to="-146" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":145_3" to="-146" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145_4" to="188" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":145_5" to="180" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":145_6" to="180" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":145_7" to="-146" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145_8" to="188" fromLane="0" toLane="0" via=":145_11_0" dir="t" state="m"/>
    <connection from=":145_11" to="188" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":153_0" to="211" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":153_1" to="193" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":153_2" to="-154" fromLane="0" toLane="0" via=":153_9_0" dir="t" state="m"/>
    <connection from=":153_9" to="-154" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":153_3" to="-154" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":153_4" to="211" fromLane="0" toLane="0" via=":153_10_0" dir="l" state="m"/>
    <connection from=":153_10" to="211" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":153_5" to="193" fromLane="0" toLane="0" via=":153_11_0" dir="t" state="m"/>
    <connection from=":153_11" to="193" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":153_6" to="193" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":153_7" to="-154" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":153_8" to="211" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1531_0" to="-1532" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1551_0" to="-1552" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1555_0" to="-1556" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1559_0" to="-1560" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":157_0" to="-440" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":157_1" to="-158" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1593_0" to="-1594" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1597_0" to="-1598" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1597_1" to="1937" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_0" to="146" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_1" to="122" fromLane="0" toLane="0" via=":16_9_0" dir="l" state="m"/>
    <connection from=":16_9" to="122" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_2" to="-17" fromLane="0" toLane="0" via=":16_10_0" dir="t" state="m"/>
    <connection from=":16_10" to="-17" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":16_3" to="-17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_4" to="146" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_5" to="122" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":16_6" to="122" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_7" to="-17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_8" to="146" fromLane="0" toLane="0" via=":16_11_0" dir="t" state="m"/>
    <connection from=":16_11" to="146" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1603_0" to="1948" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1603_1" to="-1710" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1603_2" to="-1604" fromLane="0" toLane="0" via=":1603_9_0" dir="t" state="m"/>
    <connection from=":1603_9" to="-1604" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1603_3" to="-1604" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1603_4" to="1948" fromLane="0" toLane="0" via=":1603_10_0" dir="l" state="m"/>
    <connection from=":1603_10" to="1948" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1603_5" to="-1710" fromLane="0" toLane="0" via=":1603_11_0" dir="t" state="m"/>
    <connection from=":1603_11" to="-1710" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1603_6" to="-1710" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1603_7" to="-1604" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1603_8" to="1948" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":177_0" to="-178" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":177_1" to="1935" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":179_0" to="231" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":179_1" to="221" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":179_2" to="-180" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":179_3" to="-180" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":179_4" to="231" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":179_5" to="221" fromLane="0" toLane="0" via=":179_9_0" dir="t" state="m"/>
    <connection from=":179_9" to="221" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":179_6" to="221" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":179_7" to="-180" fromLane="0" toLane="0" via=":179_10_0" dir="l" state="m"/>
    <connection from=":179_10" to="-180" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":179_8" to="231" fromLane="0" toLane="0" via=":179_11_0" dir="t" state="m"/>
    <connection from=":179_11" to="231" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1829_0" to="-1830" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1829_1" to="2073" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1829_2" to="-1935" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1829_3" to="-1935" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1829_4" to="-1830" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1829_5" to="2073" fromLane="0" toLane="0" via=":1829_9_0" dir="t" state="m"/>
    <connection from=":1829_9" to="2073" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1829_6" to="2073" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1829_7" to="-1935" fromLane="0" toLane="0" via=":1829_10_0" dir="l" state="m"/>
    <connection from=":1829_10" to="-1935" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1829_8" to="-1830" fromLane="0" toLane="0" via=":1829_11_0" dir="t" state="m"/>
    <connection from=":1829_11" to="-1830" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1831_0" to="-1832" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":187_0" to="234" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":187_1" to="232" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":187_2" to="-188" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":187_3" to="-190" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":187_4" to="-190" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":187_5" to="234" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":187_6" to="232" fromLane="0" toLane="0" via=":187_16_0" dir="l" state="m"/>
    <connection from=":187_16" to="232" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":187_7" to="-188" fromLane="0" toLane="0" via=":187_17_0" dir="t" state="m"/>
    <connection from=":187_17" to="-188" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":187_8" to="-188" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":187_9" to="-190" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":187_10" to="234" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":187_11" to="232" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":187_12" to="232" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":187_13" to="-188" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":187_14" to="-190" fromLane="0" toLane="0" via=":187_18_0" dir="l" state="m"/>
    <connection from=":187_18" to="-190" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":187_15" to="234" fromLane="0" toLane="0" via=":187_19_0" dir="t" state="m"/>
    <connection from=":187_19" to="234" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":192_0" to="-193" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":192_1" to="1832" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":192_2" to="1830" fromLane="0" toLane="0" via=":192_9_0" dir="t" state="m"/>
    <connection from=":192_9" to="1830" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":192_3" to="1830" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":192_4" to="-193" fromLane="0" toLane="0" via=":192_10_0" dir="l" state="m"/>
    <connection from=":192_10" to="-193" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":192_5" to="1832" fromLane="0" toLane="0" via=":192_11_0" dir="t" state="m"/>
    <connection from=":192_11" to="1832" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":192_6" to="1832" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":192_7" to="1830" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":192_8" to="-193" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1947_0" to="2182" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1947_1" to="2232" fromLane="0" toLane="0" via=":1947_16_0" dir="L" state="m"/>
    <connection from=":1947_16" to="2232" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1947_2" to="-1948" fromLane="0" toLane="0" via=":1947_17_0" dir="l" state="m"/>
    <connection from=":1947_17" to="-1948" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1947_3" to="2186" fromLane="0" toLane="0" via=":1947_18_0" dir="t" state="m"/>
    <connection from=":1947_18" to="2186" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1947_4" to="2186" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1947_5" to="2182" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1947_6" to="2232" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1947_7" to="-1948" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1947_8" to="-1948" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1947_9" to="2186" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1947_10" to="2182" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1947_11" to="2232" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1947_12" to="2232" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1947_13" to="-1948" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1947_14" to="2186" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1947_15" to="2182" fromLane="0" toLane="0" via=":1947_19_0" dir="t" state="m"/>
    <connection from=":1947_19" to="2182" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2_0" to="569" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_1" to="-3" fromLane="0" toLane="0" via=":2_9_0" dir="L" state="m"/>
    <connection from=":2_9" to="-3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":2_2" to="264" fromLane="0" toLane="0" via=":2_10_0" dir="t" state="m"/>
    <connection from=":2_10" to="264" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2_3" to="264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_4" to="569" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_5" to="-3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2_6" to="-3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_7" to="264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_8" to="569" fromLane="0" toLane="0" via=":2_11_0" dir="t" state="m"/>
    <connection from=":2_11" to="569" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2068_0" to="2277" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2068_1" to="-2069" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2068_2" to="2271" fromLane="0" toLane="0" via=":2068_9_0" dir="t" state="m"/>
    <connection from=":2068_9" to="2271" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2068_3" to="2271" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2068_4" to="2277" fromLane="0" toLane="0" via=":2068_10_0" dir="l" state="m"/>
    <connection from=":2068_10" to="2277" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2068_5" to="-2069" fromLane="0" toLane="0" via=":2068_11_0" dir="t" state="m"/>
    <connection from=":2068_11" to="-2069" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2068_6" to="-2069" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2068_7" to="2271" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2068_8" to="2277" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2072_0" to="-2073" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":210_0" to="1594" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":210_1" to="238" fromLane="0" toLane="0" via=":210_9_0" dir="l" state="m"/>
    <connection from=":210_9" to="238" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":210_2" to="-211" fromLane="0" toLane="0" via=":210_10_0" dir="t" state="m"/>
    <connection from=":210_10" to="-211" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":210_3" to="-211" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":210_4" to="1594" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":210_5" to="238" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":210_6" to="238" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":210_7" to="-211" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":210_8" to="1594" fromLane="0" toLane="0" via=":210_11_0" dir="t" state="m"/>
    <connection from=":210_11" to="1594" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2181_0" to="-2182" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2185_0" to="-2186" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":220_0" to="-221" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":220_1" to="577" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_2" to="-238" fromLane="0" toLane="0" via=":220_9_0" dir="t" state="m"/>
    <connection from=":220_9" to="-238" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":220_3" to="-238" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":220_4" to="-221" fromLane="0" toLane="0" via=":220_10_0" dir="l" state="m"/>
    <connection from=":220_10" to="-221" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":220_5" to="577" fromLane="0" toLane="0" via=":220_11_0" dir="t" state="m"/>
    <connection from=":220_11" to="577" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":220_6" to="577" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":220_7" to="-238" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":220_8" to="-221" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2231_0" to="-2232" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2240_0" to="-2241" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2252_0" to="-2253" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2270_0" to="-2271" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2276_0" to="-2277" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":230_0" to="-231" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":230_1" to="-232" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":233_0" to="1006" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":233_1" to="-234" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":233_2" to="580" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":233_3" to="580" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":233_4" to="1006" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":233_5" to="-234" fromLane="0" toLane="0" via=":233_9_0" dir="t" state="m"/>
    <connection from=":233_9" to="-234" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":233_6" to="-234" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":233_7" to="580" fromLane="0" toLane="0" via=":233_10_0" dir="l" state="m"/>
    <connection from=":233_10" to="580" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":233_8" to="1006" fromLane="0" toLane="0" via=":233_11_0" dir="t" state="m"/>
    <connection from=":233_11" to="1006" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":263_0" to="275" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":263_1" to="-264" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":263_2" to="327" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":263_3" to="295" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":263_4" to="295" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":263_5" to="275" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":263_6" to="-264" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_7" to="327" fromLane="0" toLane="0" via=":263_16_0" dir="t" state="m"/>
    <connection from=":263_16" to="327" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":263_8" to="327" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_9" to="295" fromLane="0" toLane="0" via=":263_17_0" dir="L" state="m"/>
    <connection from=":263_17" to="295" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":263_10" to="275" fromLane="0" toLane="0" via=":263_18_0" dir="l" state="m"/>
    <connection from=":263_18" to="275" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":263_11" to="-264" fromLane="0" toLane="0" via=":263_19_0" dir="t" state="m"/>
    <connection from=":263_19" to="-264" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":263_12" to="-264" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":263_13" to="327" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":263_14" to="295" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":263_15" to="275" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":274_0" to="-275" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":294_0" to="-295" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":294_1" to="1382" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":326_0" to="440" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":326_1" to="-327" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_0" to="599" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_1" to="190" fromLane="0" toLane="0" via=":4_9_0" dir="l" state="m"/>
    <connection from=":4_9" to="190" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_2" to="-5" fromLane="0" toLane="0" via=":4_10_0" dir="t" state="m"/>
    <connection from=":4_10" to="-5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4_3" to="-5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_4" to="599" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4_5" to="190" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4_6" to="190" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4_7" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_8" to="599" fromLane="0" toLane="0" via=":4_11_0" dir="t" state="m"/>
    <connection from=":4_11" to="599" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":568_0" to="-569" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":576_0" to="610" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":576_1" to="654" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":576_2" to="612" fromLane="0" toLane="0" via=":576_16_0" dir="L" state="m"/>
    <connection from=":576_16" to="612" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":576_3" to="-577" fromLane="0" toLane="0" via=":576_17_0" dir="t" state="m"/>
    <connection from=":576_17" to="-577" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":576_4" to="-577" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":576_5" to="610" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":576_6" to="654" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":576_7" to="612" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":576_8" to="612" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":576_9" to="-577" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":576_10" to="610" fromLane="0" toLane="0" via=":576_18_0" dir="L" state="m"/>
    <connection from=":576_18" to="610" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":576_11" to="654" fromLane="0" toLane="0" via=":576_19_0" dir="t" state="m"/>
    <connection from=":576_19" to="654" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":576_12" to="654" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":576_13" to="612" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":576_14" to="-577" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":576_15" to="610" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":579_0" to="779" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":579_1" to="-580" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":579_2" to="757" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":579_3" to="767" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":579_4" to="767" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":579_5" to="779" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":579_6" to="-580" fromLane="0" toLane="0" via=":579_16_0" dir="l" state="m"/>
    <connection from=":579_16" to="-580" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":579_7" to="757" fromLane="0" toLane="0" via=":579_17_0" dir="t" state="m"/>
    <connection from=":579_17" to="757" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":579_8" to="757" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":579_9" to="767" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":579_10" to="779" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":579_11" to="-580" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":579_12" to="-580" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":579_13" to="757" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":579_14" to="767" fromLane="0" toLane="0" via=":579_18_0" dir="l" state="m"/>
    <connection from=":579_18" to="767" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":579_15" to="779" fromLane="0" toLane="0" via=":579_19_0" dir="t" state="m"/>
    <connection from=":579_19" to="779" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":598_0" to="-757" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":598_1" to="-599" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":598_2" to="2069" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":598_3" to="2069" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":598_4" to="-757" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":598_5" to="-599" fromLane="0" toLane="0" via=":598_9_0" dir="t" state="m"/>
    <connection from=":598_9" to="-599" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":598_6" to="-599" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":598_7" to="2069" fromLane="0" toLane="0" via=":598_10_0" dir="l" state="m"/>
    <connection from=":598_10" to="2069" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":598_8" to="-757" fromLane="0" toLane="0" via=":598_11_0" dir="t" state="m"/>
    <connection from=":598_11" to="-757" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":609_0" to="794" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":609_1" to="1400" fromLane="0" toLane="0" via=":609_9_0" dir="l" state="m"/>
    <connection from=":609_9" to="1400" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":609_2" to="-610" fromLane="0" toLane="0" via=":609_10_0" dir="t" state="m"/>
    <connection from=":609_10" to="-610" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":609_3" to="-610" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":609_4" to="794" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":609_5" to="1400" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":609_6" to="1400" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":609_7" to="-610" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":609_8" to="794" fromLane="0" toLane="0" via=":609_11_0" dir="t" state="m"/>
    <connection from=":609_11" to="794" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":611_0" to="-612" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":653_0" to="1371" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":653_1" to="-654" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":766_0" to="2253" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":766_1" to="996" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":766_2" to="-767" fromLane="0" toLane="0" via=":766_16_0" dir="l" state="m"/>
    <connection from=":766_16" to="-767" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":766_3" to="2241" fromLane="0" toLane="0" via=":766_17_0" dir="t" state="m"/>
    <connection from=":766_17" to="2241" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":766_4" to="2241" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":766_5" to="2253" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":766_6" to="996" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":766_7" to="-767" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":766_8" to="-767" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":766_9" to="2241" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":766_10" to="2253" fromLane="0" toLane="0" via=":766_18_0" dir="l" state="m"/>
    <connection from=":766_18" to="2253" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":766_11" to="996" fromLane="0" toLane="0" via=":766_19_0" dir="t" state="m"/>
    <connection from=":766_19" to="996" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":766_12" to="996" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":766_13" to="-767" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":766_14" to="2241" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":766_15" to="2253" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":778_0" to="845" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":778_1" to="805" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":778_2" to="-779" fromLane="0" toLane="0" via=":778_16_0" dir="l" state="m"/>
    <connection from=":778_16" to="-779" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":778_3" to="813" fromLane="0" toLane="0" via=":778_17_0" dir="t" state="m"/>
    <connection from=":778_17" to="813" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":778_4" to="813" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":778_5" to="845" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":778_6" to="805" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":778_7" to="-779" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":778_8" to="-779" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":778_9" to="813" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":778_10" to="845" fromLane="0" toLane="0" via=":778_18_0" dir="l" state="m"/>
    <connection from=":778_18" to="845" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":778_11" to="805" fromLane="0" toLane="0" via=":778_19_0" dir="t" state="m"/>
    <connection from=":778_19" to="805" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":778_12" to="805" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":778_13" to="-779" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":778_14" to="813" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":778_15" to="845" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":793_0" to="890" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":793_1" to="864" fromLane="0" toLane="0" via=":793_9_0" dir="l" state="m"/>
    <connection from=":793_9" to="864" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":793_2" to="-794" fromLane="0" toLane="0" via=":793_10_0" dir="t" state="m"/>
    <connection from=":793_10" to="-794" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":793_3" to="-794" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":793_4" to="890" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":793_5" to="864" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":793_6" to="864" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":793_7" to="-794" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":793_8" to="890" fromLane="0" toLane="0" via=":793_11_0" dir="t" state="m"/>
    <connection from=":793_11" to="890" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":804_0" to="-1937" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":804_1" to="-1534" fromLane="0" toLane="0" via=":804_9_0" dir="l" state="m"/>
    <connection from=":804_9" to="-1534" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":804_2" to="-805" fromLane="0" toLane="0" via=":804_10_0" dir="t" state="m"/>
    <connection from=":804_10" to="-805" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":804_3" to="-805" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":804_4" to="-1937" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":804_5" to="-1534" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":804_6" to="-1534" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":804_7" to="-805" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":804_8" to="-1937" fromLane="0" toLane="0" via=":804_11_0" dir="t" state="m"/>
    <connection from=":804_11" to="-1937" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":812_0" to="-813" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":812_1" to="-996" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":844_0" to="1532" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":844_1" to="-845" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":863_0" to="1397" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":863_1" to="-864" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":889_0" to="-890" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":889_1" to="1119" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
