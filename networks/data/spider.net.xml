<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T15:34:04.869341+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="6"/>
        <spider.circle-number value="3"/>
        <spider.space-radius value="80"/>
        <spider.omit-center value="true"/>
    </spider_network>

    <output>
        <output-file value="/work/main/networks/data/spider.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="true"/>
    </tls_building>

    <random_number>
        <seed value="1"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="240.00,207.85" convBoundary="0.00,0.00,480.00,415.69" origBoundary="-240.00,-207.85,240.00,207.85" projParameter="!"/>

    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.75" length="5.88" shape="324.16,209.45 322.64,209.63 321.33,210.15 320.22,211.03 319.31,212.25"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="8.31" length="9.24" shape="324.16,209.45 321.78,209.17 319.71,208.35 317.96,206.97 316.54,205.05"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="3.65" length="4.67" shape="324.16,209.45 322.96,208.65 322.56,207.85 322.96,207.05 324.16,206.25"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="6.75" length="5.88" shape="319.31,203.45 320.22,204.67 321.33,205.55 322.64,206.07 324.16,206.25"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="8.31" length="9.24" shape="319.31,203.45 320.26,205.65 320.58,207.85 320.26,210.05 319.31,212.25"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="3.65" length="1.44" shape="319.31,203.45 319.21,204.89"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="3.65" length="3.23" shape="319.21,204.89 318.72,205.64 317.83,205.69 316.54,205.05"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.75" length="5.88" shape="316.54,210.65 317.14,209.25 317.34,207.85 317.14,206.45 316.54,205.05"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="8.31" length="2.40" shape="316.54,210.65 317.96,208.73"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="3.65" length="1.32" shape="316.54,210.65 317.72,210.06"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="8.31" length="6.84" shape="317.96,208.73 319.71,207.35 321.78,206.53 324.16,206.25"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="3.65" length="3.35" shape="317.72,210.06 317.83,210.01 318.72,210.06 319.21,210.81 319.31,212.25"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.75" length="5.88" shape="280.69,281.53 279.78,280.31 278.67,279.43 277.36,278.91 275.84,278.73"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="8.31" length="9.24" shape="280.69,281.53 279.74,279.33 279.42,277.13 279.74,274.93 280.69,272.73"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="3.65" length="4.67" shape="280.69,281.53 280.79,280.09 281.28,279.34 282.17,279.29 283.46,279.93"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.75" length="5.88" shape="283.46,274.33 282.86,275.73 282.66,277.13 282.86,278.53 283.46,279.93"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="8.31" length="9.24" shape="283.46,274.33 282.04,276.25 280.29,277.63 278.22,278.45 275.84,278.73"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="3.65" length="1.44" shape="283.46,274.33 282.17,274.97"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="3.65" length="3.23" shape="282.17,274.97 281.28,274.92 280.79,274.17 280.69,272.73"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.75" length="5.88" shape="275.84,275.53 277.36,275.35 278.67,274.83 279.78,273.95 280.69,272.73"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="8.31" length="2.40" shape="275.84,275.53 278.22,275.81"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="3.65" length="1.32" shape="275.84,275.53 276.95,276.26"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="8.31" length="6.84" shape="278.22,275.81 280.29,276.63 282.04,278.01 283.46,279.93"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="3.65" length="3.35" shape="276.95,276.26 277.04,276.33 277.44,277.13 277.04,277.93 275.84,278.73"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.75" length="5.88" shape="204.16,278.73 202.64,278.91 201.33,279.43 200.22,280.31 199.31,281.53"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="8.31" length="9.24" shape="204.16,278.73 201.78,278.45 199.71,277.63 197.96,276.25 196.54,274.33"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="3.65" length="1.44" shape="204.16,278.73 202.96,277.93"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="3.65" length="3.23" shape="202.96,277.93 202.56,277.13 202.96,276.33 204.16,275.53"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="6.75" length="5.88" shape="199.31,272.73 200.22,273.95 201.33,274.83 202.64,275.35 204.16,275.53"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="8.31" length="2.40" shape="199.31,272.73 200.26,274.93"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="3.65" length="1.32" shape="199.31,272.73 199.22,274.05"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="8.31" length="6.84" shape="200.26,274.93 200.58,277.13 200.26,279.33 199.31,281.53"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="3.65" length="3.35" shape="199.22,274.05 199.21,274.17 198.72,274.92 197.83,274.97 196.54,274.33"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="6.75" length="5.88" shape="196.54,279.93 197.14,278.53 197.34,277.13 197.14,275.73 196.54,274.33"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="8.31" length="9.24" shape="196.54,279.93 197.96,278.01 199.71,276.63 201.78,275.81 204.16,275.53"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="3.65" length="4.67" shape="196.54,279.93 197.83,279.29 198.72,279.34 199.21,280.09 199.31,281.53"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.75" length="5.88" shape="160.69,212.25 159.78,211.03 158.67,210.15 157.36,209.63 155.84,209.45"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="8.31" length="9.24" shape="160.69,212.25 159.74,210.05 159.42,207.85 159.74,205.65 160.69,203.45"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="3.65" length="1.44" shape="160.69,212.25 160.79,210.81"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="3.65" length="3.23" shape="160.79,210.81 161.28,210.06 162.17,210.01 163.46,210.65"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="6.75" length="5.88" shape="163.46,205.05 162.86,206.45 162.66,207.85 162.86,209.25 163.46,210.65"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="8.31" length="2.40" shape="163.46,205.05 162.04,206.97"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="3.65" length="1.32" shape="163.46,205.05 162.28,205.64"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="8.31" length="6.84" shape="162.04,206.97 160.29,208.35 158.22,209.17 155.84,209.45"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="3.65" length="3.35" shape="162.28,205.64 162.17,205.69 161.28,205.64 160.79,204.89 160.69,203.45"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="6.75" length="5.88" shape="155.84,206.25 157.36,206.07 158.67,205.55 159.78,204.67 160.69,203.45"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="8.31" length="9.24" shape="155.84,206.25 158.22,206.53 160.29,207.35 162.04,208.73 163.46,210.65"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="3.65" length="4.67" shape="155.84,206.25 157.04,207.05 157.44,207.85 157.04,208.65 155.84,209.45"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="6.75" length="5.88" shape="204.16,140.16 202.64,140.34 201.33,140.86 200.22,141.74 199.31,142.96"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="8.31" length="9.24" shape="204.16,140.16 201.78,139.88 199.71,139.06 197.96,137.68 196.54,135.76"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="3.65" length="4.67" shape="204.16,140.16 202.96,139.36 202.56,138.56 202.96,137.76 204.16,136.96"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="6.75" length="5.88" shape="199.31,134.16 200.22,135.38 201.33,136.26 202.64,136.78 204.16,136.96"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="8.31" length="9.24" shape="199.31,134.16 200.26,136.36 200.58,138.56 200.26,140.76 199.31,142.96"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="3.65" length="1.44" shape="199.31,134.16 199.21,135.60"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="3.65" length="3.23" shape="199.21,135.60 198.72,136.35 197.83,136.40 196.54,135.76"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="6.75" length="5.88" shape="196.54,141.36 197.14,139.96 197.34,138.56 197.14,137.16 196.54,135.76"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="8.31" length="2.40" shape="196.54,141.36 197.96,139.44"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="3.65" length="1.32" shape="196.54,141.36 197.72,140.77"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" speed="8.31" length="6.84" shape="197.96,139.44 199.71,138.06 201.78,137.24 204.16,136.96"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="3.65" length="3.35" shape="197.72,140.77 197.83,140.72 198.72,140.77 199.21,141.52 199.31,142.96"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="6.75" length="5.88" shape="280.69,142.96 279.78,141.74 278.67,140.86 277.36,140.34 275.84,140.16"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="8.31" length="9.24" shape="280.69,142.96 279.74,140.76 279.42,138.56 279.74,136.36 280.69,134.16"/>
    </edge>
    <edge id=":B6_2" function="internal">
        <lane id=":B6_2_0" index="0" speed="3.65" length="1.44" shape="280.69,142.96 280.79,141.52"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" speed="3.65" length="3.23" shape="280.79,141.52 281.28,140.77 282.17,140.72 283.46,141.36"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="6.75" length="5.88" shape="283.46,135.76 282.86,137.16 282.66,138.56 282.86,139.96 283.46,141.36"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="8.31" length="2.40" shape="283.46,135.76 282.04,137.68"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" speed="3.65" length="1.32" shape="283.46,135.76 282.28,136.35"/>
    </edge>
    <edge id=":B6_10" function="internal">
        <lane id=":B6_10_0" index="0" speed="8.31" length="6.84" shape="282.04,137.68 280.29,139.06 278.22,139.88 275.84,140.16"/>
    </edge>
    <edge id=":B6_11" function="internal">
        <lane id=":B6_11_0" index="0" speed="3.65" length="3.35" shape="282.28,136.35 282.17,136.40 281.28,136.35 280.79,135.60 280.69,134.16"/>
    </edge>
    <edge id=":B6_6" function="internal">
        <lane id=":B6_6_0" index="0" speed="6.75" length="5.88" shape="275.84,136.96 277.36,136.78 278.67,136.26 279.78,135.38 280.69,134.16"/>
    </edge>
    <edge id=":B6_7" function="internal">
        <lane id=":B6_7_0" index="0" speed="8.31" length="9.24" shape="275.84,136.96 278.22,137.24 280.29,138.06 282.04,139.44 283.46,141.36"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" speed="3.65" length="4.67" shape="275.84,136.96 277.04,137.76 277.44,138.56 277.04,139.36 275.84,140.16"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="9.55" length="12.39" shape="405.85,209.45 403.42,209.92 401.08,211.32 398.81,213.65 396.61,216.91"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="15.39" shape="405.85,209.45 390.46,209.45"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="10.70" length="3.55" shape="405.85,209.45 402.56,208.88 402.38,208.78"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="3.65" length="1.44" shape="405.85,209.45 404.65,208.65"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="10.70" length="12.19" shape="402.38,208.78 399.46,207.18 396.56,204.35 393.84,200.39"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="3.65" length="3.23" shape="404.65,208.65 404.25,207.85 404.65,207.05 405.85,206.25"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="9.55" length="12.39" shape="396.61,198.79 398.81,202.05 401.08,204.38 403.42,205.78 405.85,206.25"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="11.73" length="19.04" shape="396.61,198.79 398.58,203.32 399.23,207.85 398.58,212.38 396.61,216.91"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="7.40" length="16.80" shape="396.61,198.79 398.54,203.45 398.15,206.78 395.46,208.78 390.46,209.45"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="3.65" length="4.67" shape="396.61,198.79 396.52,200.23 396.03,200.97 395.14,201.03 393.84,200.39"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="5.67" length="9.24" shape="390.46,206.25 393.21,205.88 394.69,204.78 394.90,202.95 393.84,200.39"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="15.39" shape="390.46,206.25 405.85,206.25"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="7.40" length="4.93" shape="390.46,206.25 395.35,206.90"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="3.65" length="1.44" shape="390.46,206.25 391.66,207.05"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="7.40" length="11.87" shape="395.35,206.90 395.46,206.92 398.15,208.92 398.54,212.25 396.61,216.91"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="3.65" length="3.23" shape="391.66,207.05 392.06,207.85 391.66,208.65 390.46,209.45"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="5.67" length="9.24" shape="393.84,215.31 394.90,212.75 394.69,210.92 393.21,209.82 390.46,209.45"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="10.69" length="15.68" shape="393.84,215.31 395.46,211.58 396.00,207.85 395.46,204.12 393.84,200.39"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="10.70" length="15.73" shape="393.84,215.31 396.56,211.35 399.46,208.52 402.56,206.82 405.85,206.25"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="3.65" length="4.67" shape="393.84,215.31 395.14,214.67 396.03,214.73 396.52,215.47 396.61,216.91"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="9.55" length="12.39" shape="321.54,352.27 319.92,350.41 317.54,349.08 314.38,348.28 310.46,348.01"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="15.39" shape="321.54,352.27 313.84,338.95"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="10.70" length="3.55" shape="321.54,352.27 320.38,349.14 320.38,348.93"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="3.65" length="1.44" shape="321.54,352.27 321.63,350.83"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="10.70" length="12.19" shape="320.38,348.93 320.31,345.61 321.31,341.68 323.39,337.35"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="3.65" length="3.23" shape="321.63,350.83 322.12,350.09 323.02,350.03 324.31,350.67"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="9.55" length="12.39" shape="326.16,338.95 324.43,342.48 323.54,345.61 323.50,348.34 324.31,350.67"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="11.73" length="19.04" shape="326.16,338.95 323.21,342.91 319.62,345.74 315.36,347.44 310.46,348.01"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="7.40" length="16.80" shape="326.16,338.95 323.08,342.95 320.00,344.28 316.92,342.94 313.84,338.95"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="3.65" length="4.67" shape="326.16,338.95 324.86,339.59 323.97,339.53 323.48,338.79 323.39,337.35"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="5.67" length="9.24" shape="316.61,337.35 318.31,339.54 320.00,340.28 321.69,339.55 323.39,337.35"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="15.39" shape="316.61,337.35 324.31,350.67"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="7.40" length="4.93" shape="316.61,337.35 318.50,341.91"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="3.65" length="1.44" shape="316.61,337.35 316.52,338.79"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="7.40" length="11.87" shape="318.50,341.91 318.54,342.01 318.15,345.34 315.46,347.34 310.46,348.01"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="3.65" length="3.23" shape="316.52,338.79 316.03,339.53 315.14,339.59 313.84,338.95"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="5.67" length="9.24" shape="310.46,344.81 313.21,344.44 314.69,343.34 314.90,341.51 313.84,338.95"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="10.69" length="15.68" shape="310.46,344.81 314.50,344.34 318.00,342.94 320.96,340.61 323.39,337.35"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="10.70" length="15.73" shape="310.46,344.81 315.25,345.18 319.15,346.28 322.17,348.11 324.31,350.67"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="3.65" length="4.67" shape="310.46,344.81 311.66,345.61 312.06,346.41 311.66,347.21 310.46,348.01"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="9.55" length="12.39" shape="169.54,348.01 165.62,348.28 162.46,349.08 160.08,350.41 158.46,352.27"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="11.73" length="19.04" shape="169.54,348.01 164.64,347.44 160.38,345.74 156.79,342.91 153.84,338.95"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="7.40" length="16.80" shape="169.54,348.01 164.54,347.34 161.85,345.34 161.46,342.01 163.39,337.35"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="3.65" length="4.67" shape="169.54,348.01 168.34,347.21 167.94,346.41 168.34,345.61 169.54,344.81"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="5.67" length="9.24" shape="166.16,338.95 165.10,341.51 165.31,343.34 166.79,344.44 169.54,344.81"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="13.89" length="15.39" shape="166.16,338.95 158.46,352.27"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="7.40" length="4.93" shape="166.16,338.95 163.15,342.86"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="3.65" length="1.44" shape="166.16,338.95 164.86,339.59"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="7.40" length="11.87" shape="163.15,342.86 163.08,342.94 160.00,344.28 156.92,342.95 153.84,338.95"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="3.65" length="3.23" shape="164.86,339.59 163.97,339.53 163.48,338.79 163.39,337.35"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="5.67" length="9.24" shape="156.61,337.35 158.31,339.55 160.00,340.28 161.69,339.54 163.39,337.35"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="10.69" length="15.68" shape="156.61,337.35 159.04,340.61 162.00,342.94 165.50,344.34 169.54,344.81"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="10.70" length="15.73" shape="156.61,337.35 158.69,341.68 159.69,345.61 159.62,349.14 158.46,352.27"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="3.65" length="4.67" shape="156.61,337.35 156.52,338.79 156.03,339.53 155.14,339.59 153.84,338.95"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="9.55" length="12.39" shape="155.69,350.67 156.50,348.34 156.46,345.61 155.57,342.48 153.84,338.95"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="13.89" length="15.39" shape="155.69,350.67 163.39,337.35"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="10.70" length="3.55" shape="155.69,350.67 157.83,348.11 158.00,348.00"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="3.65" length="1.44" shape="155.69,350.67 156.98,350.03"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="10.70" length="12.19" shape="158.00,348.00 160.85,346.28 164.75,345.18 169.54,344.81"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="3.65" length="3.23" shape="156.98,350.03 157.88,350.09 158.37,350.83 158.46,352.27"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="9.55" length="12.39" shape="83.39,216.91 81.19,213.65 78.92,211.32 76.58,209.92 74.15,209.45"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="11.73" length="19.04" shape="83.39,216.91 81.42,212.38 80.77,207.85 81.42,203.32 83.39,198.79"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="7.40" length="16.80" shape="83.39,216.91 81.46,212.25 81.85,208.92 84.54,206.92 89.54,206.25"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="3.65" length="4.67" shape="83.39,216.91 83.48,215.47 83.97,214.73 84.86,214.67 86.16,215.31"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="5.67" length="9.24" shape="89.54,209.45 86.79,209.82 85.31,210.92 85.10,212.75 86.16,215.31"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="13.89" length="15.39" shape="89.54,209.45 74.15,209.45"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="7.40" length="4.93" shape="89.54,209.45 84.65,208.80"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="3.65" length="1.44" shape="89.54,209.45 88.34,208.65"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="7.40" length="11.87" shape="84.65,208.80 84.54,208.78 81.85,206.78 81.46,203.45 83.39,198.79"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="3.65" length="3.23" shape="88.34,208.65 87.94,207.85 88.34,207.05 89.54,206.25"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="5.67" length="9.24" shape="86.16,200.39 85.10,202.95 85.31,204.78 86.79,205.88 89.54,206.25"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="10.69" length="15.68" shape="86.16,200.39 84.54,204.12 84.00,207.85 84.54,211.58 86.16,215.31"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="10.70" length="15.73" shape="86.16,200.39 83.44,204.35 80.54,207.18 77.44,208.88 74.15,209.45"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="3.65" length="4.67" shape="86.16,200.39 84.86,201.03 83.97,200.97 83.48,200.23 83.39,198.79"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="9.55" length="12.39" shape="74.15,206.25 76.58,205.78 78.92,204.38 81.19,202.05 83.39,198.79"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="13.89" length="15.39" shape="74.15,206.25 89.54,206.25"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="10.70" length="3.55" shape="74.15,206.25 77.44,206.82 77.62,206.92"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="3.65" length="1.44" shape="74.15,206.25 75.35,207.05"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" speed="10.70" length="12.19" shape="77.62,206.92 80.54,208.52 83.44,211.35 86.16,215.31"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" speed="3.65" length="3.23" shape="75.35,207.05 75.75,207.85 75.35,208.65 74.15,209.45"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="5.67" length="9.24" shape="163.39,78.34 161.69,76.15 160.00,75.41 158.31,76.15 156.61,78.34"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="13.89" length="15.39" shape="163.39,78.34 155.69,65.02"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" speed="7.40" length="4.93" shape="163.39,78.34 161.50,73.78"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="3.65" length="1.44" shape="163.39,78.34 163.48,76.90"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" speed="7.40" length="11.87" shape="161.50,73.78 161.46,73.68 161.85,70.35 164.54,68.35 169.54,67.68"/>
    </edge>
    <edge id=":C5_17" function="internal">
        <lane id=":C5_17_0" index="0" speed="3.65" length="3.23" shape="163.48,76.90 163.97,76.16 164.86,76.10 166.16,76.74"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="5.67" length="9.24" shape="169.54,70.88 166.79,71.25 165.31,72.35 165.10,74.18 166.16,76.74"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="10.68" length="15.68" shape="169.54,70.88 165.50,71.35 162.00,72.75 159.04,75.08 156.61,78.34"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="10.70" length="15.73" shape="169.54,70.88 164.75,70.51 160.85,69.41 157.83,67.58 155.69,65.02"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="3.65" length="4.67" shape="169.54,70.88 168.34,70.08 167.94,69.28 168.34,68.48 169.54,67.68"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="9.55" length="12.39" shape="158.46,63.42 160.08,65.28 162.46,66.61 165.62,67.41 169.54,67.68"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="13.89" length="15.39" shape="158.46,63.42 166.16,76.74"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" speed="10.70" length="3.55" shape="158.46,63.42 159.62,66.55 159.62,66.76"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="3.65" length="1.44" shape="158.46,63.42 158.37,64.86"/>
    </edge>
    <edge id=":C5_18" function="internal">
        <lane id=":C5_18_0" index="0" speed="10.70" length="12.19" shape="159.62,66.76 159.69,70.08 158.69,74.01 156.61,78.34"/>
    </edge>
    <edge id=":C5_19" function="internal">
        <lane id=":C5_19_0" index="0" speed="3.65" length="3.23" shape="158.37,64.86 157.88,65.60 156.98,65.66 155.69,65.02"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" speed="9.55" length="12.39" shape="153.84,76.74 155.57,73.21 156.46,70.08 156.50,67.35 155.69,65.02"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="11.73" length="19.04" shape="153.84,76.74 156.79,72.78 160.38,69.95 164.64,68.25 169.54,67.68"/>
    </edge>
    <edge id=":C5_14" function="internal">
        <lane id=":C5_14_0" index="0" speed="7.40" length="16.80" shape="153.84,76.74 156.92,72.75 160.00,71.41 163.08,72.75 166.16,76.74"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" speed="3.65" length="4.67" shape="153.84,76.74 155.14,76.10 156.03,76.16 156.52,76.90 156.61,78.34"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="5.67" length="9.24" shape="323.39,78.34 321.69,76.15 320.00,75.41 318.31,76.15 316.61,78.34"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="10.68" length="15.68" shape="323.39,78.34 320.96,75.08 318.00,72.75 314.50,71.35 310.46,70.88"/>
    </edge>
    <edge id=":C6_2" function="internal">
        <lane id=":C6_2_0" index="0" speed="10.70" length="15.73" shape="323.39,78.34 321.31,74.01 320.31,70.08 320.38,66.55 321.54,63.42"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="3.65" length="4.67" shape="323.39,78.34 323.48,76.90 323.97,76.16 324.86,76.10 326.16,76.74"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="9.55" length="12.39" shape="324.31,65.02 323.50,67.35 323.54,70.08 324.43,73.21 326.16,76.74"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" speed="13.89" length="15.39" shape="324.31,65.02 316.61,78.34"/>
    </edge>
    <edge id=":C6_6" function="internal">
        <lane id=":C6_6_0" index="0" speed="10.70" length="3.55" shape="324.31,65.02 322.17,67.58 322.00,67.69"/>
    </edge>
    <edge id=":C6_7" function="internal">
        <lane id=":C6_7_0" index="0" speed="3.65" length="1.44" shape="324.31,65.02 323.02,65.66"/>
    </edge>
    <edge id=":C6_16" function="internal">
        <lane id=":C6_16_0" index="0" speed="10.70" length="12.19" shape="322.00,67.69 319.15,69.41 315.25,70.51 310.46,70.88"/>
    </edge>
    <edge id=":C6_17" function="internal">
        <lane id=":C6_17_0" index="0" speed="3.65" length="3.23" shape="323.02,65.66 322.12,65.60 321.63,64.86 321.54,63.42"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" speed="9.55" length="12.39" shape="310.46,67.68 314.38,67.41 317.54,66.61 319.92,65.28 321.54,63.42"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" speed="11.73" length="19.04" shape="310.46,67.68 315.36,68.25 319.62,69.95 323.21,72.78 326.16,76.74"/>
    </edge>
    <edge id=":C6_10" function="internal">
        <lane id=":C6_10_0" index="0" speed="7.40" length="16.80" shape="310.46,67.68 315.46,68.35 318.15,70.35 318.54,73.68 316.61,78.34"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" speed="3.65" length="4.67" shape="310.46,67.68 311.66,68.48 312.06,69.28 311.66,70.08 310.46,70.88"/>
    </edge>
    <edge id=":C6_12" function="internal">
        <lane id=":C6_12_0" index="0" speed="5.67" length="9.24" shape="313.84,76.74 314.90,74.18 314.69,72.35 313.21,71.25 310.46,70.88"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" speed="13.89" length="15.39" shape="313.84,76.74 321.54,63.42"/>
    </edge>
    <edge id=":C6_14" function="internal">
        <lane id=":C6_14_0" index="0" speed="7.40" length="4.93" shape="313.84,76.74 316.85,72.83"/>
    </edge>
    <edge id=":C6_15" function="internal">
        <lane id=":C6_15_0" index="0" speed="3.65" length="1.44" shape="313.84,76.74 315.14,76.10"/>
    </edge>
    <edge id=":C6_18" function="internal">
        <lane id=":C6_18_0" index="0" speed="7.40" length="11.87" shape="316.85,72.83 316.92,72.75 320.00,71.41 323.08,72.75 326.16,76.74"/>
    </edge>
    <edge id=":C6_19" function="internal">
        <lane id=":C6_19_0" index="0" speed="3.65" length="3.23" shape="315.14,76.10 316.03,76.16 316.52,76.90 316.61,78.34"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="11.73" length="19.04" shape="476.61,198.79 478.58,203.32 479.23,207.85 478.58,212.38 476.61,216.91"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="7.40" length="7.21" shape="476.61,198.79 478.54,203.45 478.29,205.61"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="3.65" length="1.44" shape="476.61,198.79 476.52,200.23"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="7.40" length="9.59" shape="478.29,205.61 478.15,206.78 475.46,208.78 470.46,209.45"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="3.65" length="3.23" shape="476.52,200.23 476.03,200.97 475.14,201.03 473.84,200.39"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="5.67" length="9.24" shape="470.46,206.25 473.21,205.88 474.69,204.78 474.90,202.95 473.84,200.39"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="7.40" length="16.80" shape="470.46,206.25 475.46,206.92 478.15,208.92 478.54,212.25 476.61,216.91"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="3.65" length="4.67" shape="470.46,206.25 471.66,207.05 472.06,207.85 471.66,208.65 470.46,209.45"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="5.67" length="9.24" shape="473.84,215.31 474.90,212.75 474.69,210.92 473.21,209.82 470.46,209.45"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="10.69" length="15.68" shape="473.84,215.31 475.46,211.58 476.00,207.85 475.46,204.12 473.84,200.39"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="3.65" length="1.32" shape="473.84,215.31 475.03,214.73"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="3.65" length="3.35" shape="475.03,214.73 475.14,214.67 476.03,214.73 476.52,215.47 476.61,216.91"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="11.73" length="19.04" shape="366.16,408.23 363.21,412.19 359.62,415.02 355.36,416.72 350.46,417.29"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="7.40" length="7.21" shape="366.16,408.23 363.08,412.23 361.09,413.09"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="3.65" length="1.44" shape="366.16,408.23 364.86,408.87"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="7.40" length="9.59" shape="361.09,413.09 360.00,413.56 356.92,412.22 353.84,408.23"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="3.65" length="3.23" shape="364.86,408.87 363.97,408.81 363.48,408.07 363.39,406.63"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="5.67" length="9.24" shape="356.61,406.63 358.31,408.82 360.00,409.56 361.69,408.83 363.39,406.63"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="7.40" length="16.80" shape="356.61,406.63 358.54,411.29 358.15,414.62 355.46,416.62 350.46,417.29"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="3.65" length="4.67" shape="356.61,406.63 356.52,408.07 356.03,408.81 355.14,408.87 353.84,408.23"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="5.67" length="9.24" shape="350.46,414.09 353.21,413.72 354.69,412.62 354.90,410.79 353.84,408.23"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="10.69" length="15.68" shape="350.46,414.09 354.50,413.62 358.00,412.22 360.96,409.89 363.39,406.63"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="3.65" length="1.32" shape="350.46,414.09 351.56,414.82"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="3.65" length="3.35" shape="351.56,414.82 351.66,414.89 352.06,415.69 351.66,416.49 350.46,417.29"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="11.73" length="19.04" shape="129.54,417.29 124.64,416.72 120.38,415.02 116.79,412.19 113.84,408.23"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="7.40" length="7.21" shape="129.54,417.29 124.54,416.62 122.80,415.33"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="3.65" length="1.44" shape="129.54,417.29 128.34,416.49"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="7.40" length="9.59" shape="122.80,415.33 121.85,414.62 121.46,411.29 123.39,406.63"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="3.65" length="3.23" shape="128.34,416.49 127.94,415.69 128.34,414.89 129.54,414.09"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="5.67" length="9.24" shape="126.16,408.23 125.10,410.79 125.31,412.62 126.79,413.72 129.54,414.09"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="7.40" length="16.80" shape="126.16,408.23 123.08,412.22 120.00,413.56 116.92,412.23 113.84,408.23"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="3.65" length="4.67" shape="126.16,408.23 124.86,408.87 123.97,408.81 123.48,408.07 123.39,406.63"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="5.67" length="9.24" shape="116.61,406.63 118.31,408.83 120.00,409.56 121.69,408.82 123.39,406.63"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="10.69" length="15.68" shape="116.61,406.63 119.04,409.89 122.00,412.22 125.50,413.62 129.54,414.09"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="3.65" length="1.32" shape="116.61,406.63 116.53,407.95"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="3.65" length="3.35" shape="116.53,407.95 116.52,408.07 116.03,408.81 115.14,408.87 113.84,408.23"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="11.73" length="19.04" shape="3.39,216.91 1.42,212.38 0.77,207.85 1.42,203.32 3.39,198.79"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="7.40" length="7.22" shape="3.39,216.91 1.46,212.25 1.71,210.09"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="3.65" length="1.44" shape="3.39,216.91 3.48,215.47"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="7.40" length="9.59" shape="1.71,210.09 1.85,208.92 4.54,206.92 9.54,206.25"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" speed="3.65" length="3.23" shape="3.48,215.47 3.97,214.73 4.86,214.67 6.16,215.31"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="5.67" length="9.24" shape="9.54,209.45 6.79,209.82 5.31,210.92 5.10,212.75 6.16,215.31"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="7.40" length="16.80" shape="9.54,209.45 4.54,208.78 1.85,206.78 1.46,203.45 3.39,198.79"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="3.65" length="4.67" shape="9.54,209.45 8.34,208.65 7.94,207.85 8.34,207.05 9.54,206.25"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="5.67" length="9.24" shape="6.16,200.39 5.10,202.95 5.31,204.78 6.79,205.88 9.54,206.25"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="10.69" length="15.68" shape="6.16,200.39 4.54,204.12 4.00,207.85 4.54,211.58 6.16,215.31"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="3.65" length="1.32" shape="6.16,200.39 4.97,200.97"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="3.65" length="3.35" shape="4.97,200.97 4.86,201.03 3.97,200.97 3.48,200.23 3.39,198.79"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="5.67" length="9.24" shape="123.39,9.06 121.69,6.87 120.00,6.13 118.31,6.87 116.61,9.06"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="7.40" length="16.80" shape="123.39,9.06 121.46,4.40 121.85,1.07 124.54,-0.93 129.54,-1.60"/>
    </edge>
    <edge id=":D5_2" function="internal">
        <lane id=":D5_2_0" index="0" speed="3.65" length="4.67" shape="123.39,9.06 123.48,7.62 123.97,6.88 124.86,6.82 126.16,7.46"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="5.67" length="9.24" shape="129.54,1.60 126.79,1.97 125.31,3.07 125.10,4.90 126.16,7.46"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="10.69" length="15.68" shape="129.54,1.60 125.50,2.07 122.00,3.47 119.04,5.80 116.61,9.06"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="3.65" length="1.32" shape="129.54,1.60 128.44,0.87"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="3.65" length="3.35" shape="128.44,0.87 128.34,0.80 127.94,0.00 128.34,-0.80 129.54,-1.60"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" speed="11.73" length="19.04" shape="113.84,7.46 116.79,3.50 120.38,0.67 124.64,-1.03 129.54,-1.60"/>
    </edge>
    <edge id=":D5_7" function="internal">
        <lane id=":D5_7_0" index="0" speed="7.40" length="7.21" shape="113.84,7.46 116.92,3.47 118.91,2.60"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="3.65" length="1.44" shape="113.84,7.46 115.14,6.82"/>
    </edge>
    <edge id=":D5_10" function="internal">
        <lane id=":D5_10_0" index="0" speed="7.40" length="9.59" shape="118.91,2.60 120.00,2.13 123.08,3.47 126.16,7.46"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" speed="3.65" length="3.23" shape="115.14,6.82 116.03,6.88 116.52,7.62 116.61,9.06"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="5.67" length="9.24" shape="363.39,9.06 361.69,6.87 360.00,6.13 358.31,6.87 356.61,9.06"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="10.69" length="15.68" shape="363.39,9.06 360.96,5.80 358.00,3.47 354.50,2.07 350.46,1.60"/>
    </edge>
    <edge id=":D6_2" function="internal">
        <lane id=":D6_2_0" index="0" speed="3.65" length="1.32" shape="363.39,9.06 363.47,7.74"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" speed="3.65" length="3.35" shape="363.47,7.74 363.48,7.62 363.97,6.88 364.86,6.82 366.16,7.46"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="11.73" length="19.04" shape="350.46,-1.60 355.36,-1.03 359.62,0.67 363.21,3.50 366.16,7.46"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" speed="7.40" length="7.22" shape="350.46,-1.60 355.46,-0.93 357.20,0.36"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" speed="3.65" length="1.44" shape="350.46,-1.60 351.66,-0.80"/>
    </edge>
    <edge id=":D6_10" function="internal">
        <lane id=":D6_10_0" index="0" speed="7.40" length="9.59" shape="357.20,0.36 358.15,1.07 358.54,4.40 356.61,9.06"/>
    </edge>
    <edge id=":D6_11" function="internal">
        <lane id=":D6_11_0" index="0" speed="3.65" length="3.23" shape="351.66,-0.80 352.06,0.00 351.66,0.80 350.46,1.60"/>
    </edge>
    <edge id=":D6_6" function="internal">
        <lane id=":D6_6_0" index="0" speed="5.67" length="9.24" shape="353.84,7.46 354.90,4.90 354.69,3.07 353.21,1.97 350.46,1.60"/>
    </edge>
    <edge id=":D6_7" function="internal">
        <lane id=":D6_7_0" index="0" speed="7.40" length="16.80" shape="353.84,7.46 356.92,3.47 360.00,2.13 363.08,3.47 366.16,7.46"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" speed="3.65" length="4.67" shape="353.84,7.46 355.14,6.82 356.03,6.88 356.52,7.62 356.61,9.06"/>
    </edge>

    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="71.68" shape="319.31,212.25 283.46,274.33"/>
    </edge>
    <edge id="B1B6" from="B1" to="B6" priority="-1">
        <lane id="B1B6_0" index="0" speed="13.89" length="71.69" shape="316.54,205.05 280.69,142.96"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="66.30" shape="324.16,206.25 390.46,206.25"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="71.68" shape="280.69,272.73 316.54,210.65"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="71.69" shape="275.84,278.73 204.16,278.73"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="66.30" shape="283.46,279.93 316.61,337.35"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="71.69" shape="204.16,275.53 275.84,275.53"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="71.68" shape="196.54,274.33 160.69,212.25"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="66.30" shape="199.31,281.53 166.16,338.95"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="71.68" shape="163.46,210.65 199.31,272.73"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="71.69" shape="160.69,203.45 196.54,141.36"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="66.30" shape="155.84,209.45 89.54,209.45"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="71.69" shape="199.31,142.96 163.46,205.05"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="13.89" length="71.69" shape="204.16,136.96 275.84,136.96"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="66.30" shape="196.54,135.76 163.39,78.34"/>
    </edge>
    <edge id="B6B1" from="B6" to="B1" priority="-1">
        <lane id="B6B1_0" index="0" speed="13.89" length="71.69" shape="283.46,141.36 319.31,203.45"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="13.89" length="71.69" shape="275.84,140.16 204.16,140.16"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="13.89" length="66.30" shape="280.69,134.16 313.84,76.74"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="66.30" shape="390.46,209.45 324.16,209.45"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="140.91" shape="396.61,216.91 326.16,338.95"/>
    </edge>
    <edge id="C1C6" from="C1" to="C6" priority="-1">
        <lane id="C1C6_0" index="0" speed="13.89" length="140.92" shape="393.84,200.39 323.39,78.34"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="64.61" shape="405.85,206.25 470.46,206.25"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="66.30" shape="313.84,338.95 280.69,281.53"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="140.91" shape="323.39,337.35 393.84,215.31"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="140.91" shape="310.46,348.01 169.54,348.01"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="64.61" shape="324.31,350.67 356.61,406.63"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="66.30" shape="163.39,337.35 196.54,279.93"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="140.91" shape="169.54,344.81 310.46,344.81"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="140.91" shape="153.84,338.95 83.39,216.91"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="64.61" shape="158.46,352.27 126.16,408.23"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="66.30" shape="89.54,206.25 155.84,206.25"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="140.91" shape="86.16,215.31 156.61,337.35"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="140.92" shape="83.39,198.79 153.84,76.74"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="64.61" shape="74.15,209.45 9.54,209.45"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="66.30" shape="166.16,76.74 199.31,134.16"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="140.92" shape="156.61,78.34 86.16,200.39"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" speed="13.89" length="140.91" shape="169.54,67.68 310.46,67.68"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="13.89" length="64.61" shape="155.69,65.02 123.39,9.06"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" speed="13.89" length="66.30" shape="316.61,78.34 283.46,135.76"/>
    </edge>
    <edge id="C6C1" from="C6" to="C1" priority="-1">
        <lane id="C6C1_0" index="0" speed="13.89" length="140.92" shape="326.16,76.74 396.61,198.79"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" speed="13.89" length="140.91" shape="310.46,70.88 169.54,70.88"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" speed="13.89" length="64.61" shape="321.54,63.42 353.84,7.46"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="64.61" shape="470.46,209.45 405.85,209.45"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="220.91" shape="476.61,216.91 366.16,408.23"/>
    </edge>
    <edge id="D1D6" from="D1" to="D6" priority="-1">
        <lane id="D1D6_0" index="0" speed="13.89" length="220.92" shape="473.84,200.39 363.39,9.06"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="64.61" shape="353.84,408.23 321.54,352.27"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="220.91" shape="363.39,406.63 473.84,215.31"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="220.91" shape="350.46,417.29 129.54,417.29"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="64.61" shape="123.39,406.63 155.69,350.67"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="220.91" shape="129.54,414.09 350.46,414.09"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="220.91" shape="113.84,408.23 3.39,216.91"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="64.61" shape="9.54,206.25 74.15,206.25"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="220.91" shape="6.16,215.31 116.61,406.63"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="220.92" shape="3.39,198.79 113.84,7.46"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="64.61" shape="126.16,7.46 158.46,63.42"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="13.89" length="220.92" shape="116.61,9.06 6.16,200.39"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" speed="13.89" length="220.91" shape="129.54,-1.60 350.46,-1.60"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" speed="13.89" length="64.61" shape="356.61,9.06 324.31,65.02"/>
    </edge>
    <edge id="D6D1" from="D6" to="D1" priority="-1">
        <lane id="D6D1_0" index="0" speed="13.89" length="220.92" shape="366.16,7.46 476.61,198.79"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" speed="13.89" length="220.91" shape="350.46,1.60 129.54,1.60"/>
    </edge>

    <junction id="B1" type="priority" x="320.00" y="207.85" incLanes="C1B1_0 B6B1_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_9_0 :B1_6_0 :B1_10_0 :B1_11_0" shape="324.16,211.05 324.16,204.65 322.75,204.43 322.14,204.15 321.59,203.76 321.11,203.26 320.69,202.65 315.15,205.85 315.66,207.18 315.73,207.85 315.66,208.52 315.47,209.18 315.15,209.85 320.69,213.05 321.59,211.94 322.14,211.55 322.75,211.27 323.42,211.11">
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
    <junction id="B2" type="priority" x="280.00" y="277.13" incLanes="C2B2_0 B1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_9_0 :B2_6_0 :B2_10_0 :B2_11_0" shape="279.31,282.33 284.85,279.13 284.34,277.80 284.27,277.13 284.34,276.46 284.53,275.80 284.85,275.13 279.31,271.93 278.41,273.04 277.86,273.43 277.25,273.71 276.58,273.87 275.84,273.93 275.84,280.33 277.25,280.55 277.86,280.83 278.41,281.22 278.89,281.72">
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
    <junction id="B3" type="priority" x="200.00" y="277.13" incLanes="B2B3_0 B4B3_0 C3B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_9_0 :B3_3_0 :B3_10_0 :B3_11_0 :B3_6_0 :B3_7_0 :B3_8_0" shape="204.16,280.33 204.16,273.93 202.75,273.71 202.14,273.43 201.59,273.04 201.11,272.54 200.69,271.93 195.15,275.13 195.66,276.46 195.73,277.13 195.66,277.80 195.47,278.46 195.15,279.13 200.69,282.33 201.59,281.22 202.14,280.83 202.75,280.55 203.42,280.39">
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
    <junction id="B4" type="priority" x="160.00" y="207.85" incLanes="B3B4_0 B5B4_0 C4B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_9_0 :B4_3_0 :B4_10_0 :B4_11_0 :B4_6_0 :B4_7_0 :B4_8_0" shape="159.31,213.05 164.85,209.85 164.34,208.52 164.27,207.85 164.34,207.18 164.53,206.52 164.85,205.85 159.31,202.65 158.41,203.76 157.86,204.15 157.25,204.43 156.58,204.59 155.84,204.65 155.84,211.05 157.25,211.27 157.86,211.55 158.41,211.94 158.89,212.44">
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
    <junction id="B5" type="priority" x="200.00" y="138.56" incLanes="B6B5_0 C5B5_0 B4B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_2_0 :B5_3_0 :B5_4_0 :B5_9_0 :B5_6_0 :B5_10_0 :B5_11_0" shape="204.16,141.76 204.16,135.36 202.75,135.14 202.14,134.86 201.59,134.47 201.11,133.97 200.69,133.36 195.15,136.56 195.66,137.89 195.73,138.56 195.66,139.23 195.47,139.89 195.15,140.56 200.69,143.76 201.59,142.65 202.14,142.26 202.75,141.98 203.42,141.82">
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
    <junction id="B6" type="priority" x="280.00" y="138.56" incLanes="B1B6_0 C6B6_0 B5B6_0" intLanes=":B6_0_0 :B6_1_0 :B6_9_0 :B6_3_0 :B6_10_0 :B6_11_0 :B6_6_0 :B6_7_0 :B6_8_0" shape="279.31,143.76 284.85,140.56 284.34,139.23 284.27,138.56 284.34,137.89 284.53,137.23 284.85,136.56 279.31,133.36 278.41,134.47 277.86,134.86 277.25,135.14 276.58,135.30 275.84,135.36 275.84,141.76 277.25,141.98 277.86,142.26 278.41,142.65 278.89,143.15">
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
    <junction id="C1" type="priority" x="400.00" y="207.85" incLanes="D1C1_0 C6C1_0 B1C1_0 C2C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_16_0 :C1_17_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_18_0 :C1_19_0 :C1_12_0 :C1_13_0 :C1_14_0 :C1_15_0" shape="405.85,211.05 405.85,204.65 403.20,203.91 401.89,202.98 400.58,201.69 399.29,200.02 398.00,197.99 392.46,201.19 393.12,203.11 392.96,203.78 392.46,204.27 391.62,204.55 390.46,204.65 390.46,211.05 392.46,211.43 392.96,211.92 393.12,212.59 392.96,213.46 392.46,214.51 398.00,217.71 399.29,215.68 400.58,214.01 401.89,212.72 403.20,211.79 404.52,211.24">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="320.00" y="346.41" incLanes="D2C2_0 C1C2_0 B2C2_0 C3C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_16_0 :C2_17_0 :C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_18_0 :C2_19_0 :C2_12_0 :C2_13_0 :C2_14_0 :C2_15_0" shape="320.15,353.07 325.70,349.87 325.01,347.21 325.16,345.61 325.63,343.83 326.42,341.88 327.54,339.75 322.00,336.55 320.67,338.09 320.00,338.28 319.33,338.09 318.67,337.51 318.00,336.55 312.46,339.75 313.12,341.67 312.96,342.34 312.46,342.83 311.62,343.11 310.46,343.21 310.46,349.61 312.86,349.71 314.95,349.99 316.73,350.48 318.19,351.15 319.33,352.02">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0111011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="160.00" y="346.41" incLanes="C2C3_0 B3C3_0 C4C3_0 D3C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_5_0 :C3_16_0 :C3_17_0 :C3_8_0 :C3_9_0 :C3_10_0 :C3_11_0 :C3_12_0 :C3_13_0 :C3_18_0 :C3_19_0" shape="169.54,349.61 169.54,343.21 167.54,342.83 167.04,342.34 166.88,341.67 167.04,340.80 167.54,339.75 162.00,336.55 160.67,338.09 160.00,338.28 159.33,338.09 158.67,337.51 158.00,336.55 152.46,339.75 153.58,341.88 154.37,343.83 154.84,345.61 154.99,347.21 154.81,348.63 154.30,349.87 159.85,353.07 161.81,351.15 163.27,350.48 165.05,349.99 167.14,349.71">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110011101100000" foes="0110011111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0111000000000000" foes="0111111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100111" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000000110000" foes="0000011001111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="C4" type="priority" x="80.00" y="207.85" incLanes="C3C4_0 B4C4_0 C5C4_0 D4C4_0" intLanes=":C4_0_0 :C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_5_0 :C4_16_0 :C4_17_0 :C4_8_0 :C4_9_0 :C4_10_0 :C4_11_0 :C4_12_0 :C4_13_0 :C4_18_0 :C4_19_0" shape="82.00,217.71 87.54,214.51 86.88,212.59 87.04,211.92 87.54,211.43 88.38,211.15 89.54,211.05 89.54,204.65 87.54,204.27 87.04,203.78 86.88,203.11 87.04,202.24 87.54,201.19 82.00,197.99 80.71,200.02 79.42,201.69 78.11,202.98 76.80,203.91 75.48,204.46 74.15,204.65 74.15,211.05 76.80,211.79 78.11,212.72 79.42,214.01 80.71,215.68">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110011101100000" foes="0110011111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0111000000000000" foes="0111111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100111" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000000110000" foes="0000011001111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="C5" type="priority" x="160.00" y="69.28" incLanes="B5C5_0 C6C5_0 D5C5_0 C4C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_16_0 :C5_17_0 :C5_4_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_8_0 :C5_9_0 :C5_18_0 :C5_19_0 :C5_12_0 :C5_13_0 :C5_14_0 :C5_15_0" shape="162.00,79.14 167.54,75.94 166.88,74.02 167.04,73.35 167.54,72.86 168.38,72.58 169.54,72.48 169.54,66.08 167.14,65.98 165.05,65.70 163.27,65.21 161.81,64.54 160.67,63.67 159.85,62.62 154.30,65.82 154.99,68.48 154.84,70.08 154.37,71.86 153.58,73.81 152.46,75.94 158.00,79.14 159.33,77.60 160.00,77.41 160.67,77.60 161.33,78.18">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000011100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000011" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="C6" type="priority" x="320.00" y="69.28" incLanes="C1C6_0 D6C6_0 C5C6_0 B6C6_0" intLanes=":C6_0_0 :C6_1_0 :C6_2_0 :C6_3_0 :C6_4_0 :C6_5_0 :C6_16_0 :C6_17_0 :C6_8_0 :C6_9_0 :C6_10_0 :C6_11_0 :C6_12_0 :C6_13_0 :C6_18_0 :C6_19_0" shape="322.00,79.14 327.54,75.94 326.42,73.81 325.63,71.86 325.16,70.08 325.01,68.48 325.19,67.06 325.70,65.82 320.15,62.62 318.19,64.54 316.73,65.21 314.95,65.70 312.86,65.98 310.46,66.08 310.46,72.48 312.46,72.86 312.96,73.35 313.12,74.02 312.96,74.89 312.46,75.94 318.00,79.14 319.33,77.60 320.00,77.41 320.67,77.60 321.33,78.18">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110011101100000" foes="0110011111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011000000000000" foes="0111111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100111" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000001110000" foes="0000011001111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="D1" type="priority" x="480.00" y="207.85" incLanes="D6D1_0 C1D1_0 D2D1_0" intLanes=":D1_0_0 :D1_9_0 :D1_10_0 :D1_3_0 :D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_11_0" shape="478.00,197.99 472.46,201.19 473.12,203.11 472.96,203.78 472.46,204.27 471.62,204.55 470.46,204.65 470.46,211.05 472.46,211.43 472.96,211.92 473.12,212.59 472.96,213.46 472.46,214.51 478.00,217.71 479.58,214.43 480.53,211.14 480.85,207.85 480.53,204.56 479.58,201.27">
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
    <junction id="D2" type="priority" x="360.00" y="415.69" incLanes="D1D2_0 C2D2_0 D3D2_0" intLanes=":D2_0_0 :D2_9_0 :D2_10_0 :D2_3_0 :D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0 :D2_11_0" shape="367.54,409.03 362.00,405.83 360.67,407.37 360.00,407.56 359.33,407.37 358.67,406.79 358.00,405.83 352.46,409.03 353.12,410.95 352.96,411.62 352.46,412.11 351.62,412.39 350.46,412.49 350.46,418.89 354.10,418.62 357.42,417.79 360.42,416.42 363.11,414.51 365.49,412.04">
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
    <junction id="D3" type="priority" x="120.00" y="415.69" incLanes="D2D3_0 C3D3_0 D4D3_0" intLanes=":D3_0_0 :D3_9_0 :D3_10_0 :D3_3_0 :D3_4_0 :D3_5_0 :D3_6_0 :D3_7_0 :D3_11_0" shape="129.54,418.89 129.54,412.49 127.54,412.11 127.04,411.62 126.88,410.95 127.04,410.08 127.54,409.03 122.00,405.83 120.67,407.37 120.00,407.56 119.33,407.37 118.67,406.79 118.00,405.83 112.46,409.03 114.51,412.04 116.89,414.51 119.58,416.42 122.58,417.79 125.90,418.62">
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
    <junction id="D4" type="priority" x="0.00" y="207.85" incLanes="D3D4_0 C4D4_0 D5D4_0" intLanes=":D4_0_0 :D4_9_0 :D4_10_0 :D4_3_0 :D4_4_0 :D4_5_0 :D4_6_0 :D4_7_0 :D4_11_0" shape="2.00,217.71 7.54,214.51 6.88,212.59 7.04,211.92 7.54,211.43 8.38,211.15 9.54,211.05 9.54,204.65 7.54,204.27 7.04,203.78 6.88,203.11 7.04,202.24 7.54,201.19 2.00,197.99 0.42,201.27 -0.53,204.56 -0.85,207.85 -0.53,211.14 0.42,214.43">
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
    <junction id="D5" type="priority" x="120.00" y="0.00" incLanes="C5D5_0 D6D5_0 D4D5_0" intLanes=":D5_0_0 :D5_1_0 :D5_2_0 :D5_3_0 :D5_4_0 :D5_9_0 :D5_6_0 :D5_10_0 :D5_11_0" shape="122.00,9.86 127.54,6.66 126.88,4.74 127.04,4.07 127.54,3.58 128.38,3.30 129.54,3.20 129.54,-3.20 125.90,-2.93 122.58,-2.10 119.58,-0.73 116.89,1.18 114.51,3.65 112.46,6.66 118.00,9.86 119.33,8.32 120.00,8.13 120.67,8.32 121.33,8.90">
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
    <junction id="D6" type="priority" x="360.00" y="0.00" incLanes="D1D6_0 D5D6_0 C6D6_0" intLanes=":D6_0_0 :D6_1_0 :D6_9_0 :D6_3_0 :D6_10_0 :D6_11_0 :D6_6_0 :D6_7_0 :D6_8_0" shape="362.00,9.86 367.54,6.66 365.49,3.65 363.11,1.18 360.42,-0.73 357.42,-2.10 354.10,-2.93 350.46,-3.20 350.46,3.20 352.46,3.58 352.96,4.07 353.12,4.74 352.96,5.61 352.46,6.66 358.00,9.86 359.33,8.32 360.00,8.13 360.67,8.32 361.33,8.90">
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

    <junction id=":B1_9_0" type="internal" x="319.21" y="204.89" incLanes=":B1_5_0 B2B1_0 C1B1_0" intLanes=":B1_1_0 :B1_6_0"/>
    <junction id=":B1_10_0" type="internal" x="317.96" y="208.73" incLanes=":B1_7_0 B6B1_0" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0"/>
    <junction id=":B1_11_0" type="internal" x="317.72" y="210.06" incLanes=":B1_8_0 B6B1_0 C1B1_0" intLanes=":B1_0_0 :B1_4_0"/>
    <junction id=":B2_9_0" type="internal" x="282.17" y="274.97" incLanes=":B2_5_0 B3B2_0 C2B2_0" intLanes=":B2_1_0 :B2_6_0"/>
    <junction id=":B2_10_0" type="internal" x="278.22" y="275.81" incLanes=":B2_7_0 B1B2_0" intLanes=":B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0"/>
    <junction id=":B2_11_0" type="internal" x="276.95" y="276.26" incLanes=":B2_8_0 B1B2_0 C2B2_0" intLanes=":B2_0_0 :B2_4_0"/>
    <junction id=":B3_9_0" type="internal" x="202.96" y="277.93" incLanes=":B3_2_0 B4B3_0 C3B3_0" intLanes=":B3_3_0 :B3_7_0"/>
    <junction id=":B3_10_0" type="internal" x="200.26" y="274.93" incLanes=":B3_4_0 B2B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_7_0 :B3_8_0"/>
    <junction id=":B3_11_0" type="internal" x="199.22" y="274.05" incLanes=":B3_5_0 B2B3_0 C3B3_0" intLanes=":B3_1_0 :B3_6_0"/>
    <junction id=":B4_9_0" type="internal" x="160.79" y="210.81" incLanes=":B4_2_0 B5B4_0 C4B4_0" intLanes=":B4_3_0 :B4_7_0"/>
    <junction id=":B4_10_0" type="internal" x="162.04" y="206.97" incLanes=":B4_4_0 B3B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_7_0 :B4_8_0"/>
    <junction id=":B4_11_0" type="internal" x="162.28" y="205.64" incLanes=":B4_5_0 B3B4_0 C4B4_0" intLanes=":B4_1_0 :B4_6_0"/>
    <junction id=":B5_9_0" type="internal" x="199.21" y="135.60" incLanes=":B5_5_0 B4B5_0 B6B5_0" intLanes=":B5_1_0 :B5_6_0"/>
    <junction id=":B5_10_0" type="internal" x="197.96" y="139.44" incLanes=":B5_7_0 C5B5_0" intLanes=":B5_1_0 :B5_2_0 :B5_3_0 :B5_4_0"/>
    <junction id=":B5_11_0" type="internal" x="197.72" y="140.77" incLanes=":B5_8_0 B6B5_0 C5B5_0" intLanes=":B5_0_0 :B5_4_0"/>
    <junction id=":B6_9_0" type="internal" x="280.79" y="141.52" incLanes=":B6_2_0 B5B6_0 C6B6_0" intLanes=":B6_3_0 :B6_7_0"/>
    <junction id=":B6_10_0" type="internal" x="282.04" y="137.68" incLanes=":B6_4_0 B1B6_0" intLanes=":B6_0_0 :B6_1_0 :B6_7_0 :B6_8_0"/>
    <junction id=":B6_11_0" type="internal" x="282.28" y="136.35" incLanes=":B6_5_0 B1B6_0 B5B6_0" intLanes=":B6_1_0 :B6_6_0"/>
    <junction id=":C1_16_0" type="internal" x="402.38" y="208.78" incLanes=":C1_2_0 B1C1_0" intLanes=":C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_13_0 :C1_14_0"/>
    <junction id=":C1_17_0" type="internal" x="404.65" y="208.65" incLanes=":C1_3_0 B1C1_0 C2C1_0 C6C1_0" intLanes=":C1_4_0 :C1_9_0 :C1_14_0"/>
    <junction id=":C1_18_0" type="internal" x="395.35" y="206.90" incLanes=":C1_10_0 D1C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_5_0 :C1_6_0 :C1_13_0 :C1_14_0 :C1_15_0"/>
    <junction id=":C1_19_0" type="internal" x="391.66" y="207.05" incLanes=":C1_11_0 C2C1_0 C6C1_0 D1C1_0" intLanes=":C1_1_0 :C1_6_0 :C1_12_0"/>
    <junction id=":C2_16_0" type="internal" x="320.38" y="348.93" incLanes=":C2_2_0 B2C2_0" intLanes=":C2_5_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_13_0 :C2_14_0"/>
    <junction id=":C2_17_0" type="internal" x="321.63" y="350.83" incLanes=":C2_3_0 B2C2_0 C1C2_0 C3C2_0" intLanes=":C2_4_0 :C2_9_0 :C2_14_0"/>
    <junction id=":C2_18_0" type="internal" x="318.50" y="341.91" incLanes=":C2_10_0 D2C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_5_0 :C2_6_0 :C2_13_0 :C2_14_0 :C2_15_0"/>
    <junction id=":C2_19_0" type="internal" x="316.52" y="338.79" incLanes=":C2_11_0 C1C2_0 C3C2_0 D2C2_0" intLanes=":C2_1_0 :C2_6_0 :C2_12_0"/>
    <junction id=":C3_16_0" type="internal" x="163.15" y="342.86" incLanes=":C3_6_0 D3C3_0" intLanes=":C3_1_0 :C3_2_0 :C3_9_0 :C3_10_0 :C3_11_0 :C3_12_0 :C3_13_0"/>
    <junction id=":C3_17_0" type="internal" x="164.86" y="339.59" incLanes=":C3_7_0 C2C3_0 C4C3_0 D3C3_0" intLanes=":C3_2_0 :C3_8_0 :C3_13_0"/>
    <junction id=":C3_18_0" type="internal" x="158.00" y="348.00" incLanes=":C3_14_0 B3C3_0" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_5_0 :C3_9_0 :C3_10_0"/>
    <junction id=":C3_19_0" type="internal" x="156.98" y="350.03" incLanes=":C3_15_0 B3C3_0 C2C3_0 C4C3_0" intLanes=":C3_0_0 :C3_5_0 :C3_10_0"/>
    <junction id=":C4_16_0" type="internal" x="84.65" y="208.80" incLanes=":C4_6_0 D4C4_0" intLanes=":C4_1_0 :C4_2_0 :C4_9_0 :C4_10_0 :C4_11_0 :C4_12_0 :C4_13_0"/>
    <junction id=":C4_17_0" type="internal" x="88.34" y="208.65" incLanes=":C4_7_0 C3C4_0 C5C4_0 D4C4_0" intLanes=":C4_2_0 :C4_8_0 :C4_13_0"/>
    <junction id=":C4_18_0" type="internal" x="77.62" y="206.92" incLanes=":C4_14_0 B4C4_0" intLanes=":C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_5_0 :C4_9_0 :C4_10_0"/>
    <junction id=":C4_19_0" type="internal" x="75.35" y="207.05" incLanes=":C4_15_0 B4C4_0 C3C4_0 C5C4_0" intLanes=":C4_0_0 :C4_5_0 :C4_10_0"/>
    <junction id=":C5_16_0" type="internal" x="161.50" y="73.78" incLanes=":C5_2_0 D5C5_0" intLanes=":C5_5_0 :C5_6_0 :C5_7_0 :C5_8_0 :C5_9_0 :C5_13_0 :C5_14_0"/>
    <junction id=":C5_17_0" type="internal" x="163.48" y="76.90" incLanes=":C5_3_0 C4C5_0 C6C5_0 D5C5_0" intLanes=":C5_4_0 :C5_9_0 :C5_14_0"/>
    <junction id=":C5_18_0" type="internal" x="159.62" y="66.76" incLanes=":C5_10_0 B5C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_5_0 :C5_6_0 :C5_13_0 :C5_14_0 :C5_15_0"/>
    <junction id=":C5_19_0" type="internal" x="158.37" y="64.86" incLanes=":C5_11_0 B5C5_0 C4C5_0 C6C5_0" intLanes=":C5_1_0 :C5_6_0 :C5_12_0"/>
    <junction id=":C6_16_0" type="internal" x="322.00" y="67.69" incLanes=":C6_6_0 B6C6_0" intLanes=":C6_1_0 :C6_2_0 :C6_9_0 :C6_10_0 :C6_11_0 :C6_12_0 :C6_13_0"/>
    <junction id=":C6_17_0" type="internal" x="323.02" y="65.66" incLanes=":C6_7_0 B6C6_0 C1C6_0 C5C6_0" intLanes=":C6_2_0 :C6_8_0 :C6_13_0"/>
    <junction id=":C6_18_0" type="internal" x="316.85" y="72.83" incLanes=":C6_14_0 D6C6_0" intLanes=":C6_1_0 :C6_2_0 :C6_3_0 :C6_4_0 :C6_5_0 :C6_9_0 :C6_10_0"/>
    <junction id=":C6_19_0" type="internal" x="315.14" y="76.10" incLanes=":C6_15_0 C1C6_0 C5C6_0 D6C6_0" intLanes=":C6_0_0 :C6_5_0 :C6_10_0"/>
    <junction id=":D1_9_0" type="internal" x="478.29" y="205.61" incLanes=":D1_1_0 D2D1_0" intLanes=":D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0"/>
    <junction id=":D1_10_0" type="internal" x="476.52" y="200.23" incLanes=":D1_2_0 C1D1_0 D2D1_0" intLanes=":D1_3_0 :D1_7_0"/>
    <junction id=":D1_11_0" type="internal" x="475.03" y="214.73" incLanes=":D1_8_0 C1D1_0 D6D1_0" intLanes=":D1_0_0 :D1_4_0"/>
    <junction id=":D2_9_0" type="internal" x="361.09" y="413.09" incLanes=":D2_1_0 D3D2_0" intLanes=":D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0"/>
    <junction id=":D2_10_0" type="internal" x="364.86" y="408.87" incLanes=":D2_2_0 C2D2_0 D3D2_0" intLanes=":D2_3_0 :D2_7_0"/>
    <junction id=":D2_11_0" type="internal" x="351.56" y="414.82" incLanes=":D2_8_0 C2D2_0 D1D2_0" intLanes=":D2_0_0 :D2_4_0"/>
    <junction id=":D3_9_0" type="internal" x="122.80" y="415.33" incLanes=":D3_1_0 D4D3_0" intLanes=":D3_4_0 :D3_5_0 :D3_6_0 :D3_7_0"/>
    <junction id=":D3_10_0" type="internal" x="128.34" y="416.49" incLanes=":D3_2_0 C3D3_0 D4D3_0" intLanes=":D3_3_0 :D3_7_0"/>
    <junction id=":D3_11_0" type="internal" x="116.53" y="407.95" incLanes=":D3_8_0 C3D3_0 D2D3_0" intLanes=":D3_0_0 :D3_4_0"/>
    <junction id=":D4_9_0" type="internal" x="1.71" y="210.09" incLanes=":D4_1_0 D5D4_0" intLanes=":D4_4_0 :D4_5_0 :D4_6_0 :D4_7_0"/>
    <junction id=":D4_10_0" type="internal" x="3.48" y="215.47" incLanes=":D4_2_0 C4D4_0 D5D4_0" intLanes=":D4_3_0 :D4_7_0"/>
    <junction id=":D4_11_0" type="internal" x="4.97" y="200.97" incLanes=":D4_8_0 C4D4_0 D3D4_0" intLanes=":D4_0_0 :D4_4_0"/>
    <junction id=":D5_9_0" type="internal" x="128.44" y="0.87" incLanes=":D5_5_0 C5D5_0 D4D5_0" intLanes=":D5_1_0 :D5_6_0"/>
    <junction id=":D5_10_0" type="internal" x="118.91" y="2.60" incLanes=":D5_7_0 D6D5_0" intLanes=":D5_1_0 :D5_2_0 :D5_3_0 :D5_4_0"/>
    <junction id=":D5_11_0" type="internal" x="115.14" y="6.82" incLanes=":D5_8_0 C5D5_0 D6D5_0" intLanes=":D5_0_0 :D5_4_0"/>
    <junction id=":D6_9_0" type="internal" x="363.47" y="7.74" incLanes=":D6_2_0 C6D6_0 D5D6_0" intLanes=":D6_3_0 :D6_7_0"/>
    <junction id=":D6_10_0" type="internal" x="357.20" y="0.36" incLanes=":D6_4_0 D1D6_0" intLanes=":D6_0_0 :D6_1_0 :D6_7_0 :D6_8_0"/>
    <junction id=":D6_11_0" type="internal" x="351.66" y="-0.80" incLanes=":D6_5_0 C6D6_0 D1D6_0" intLanes=":D6_1_0 :D6_6_0"/>

    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" dir="l" state="M"/>
    <connection from="B1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" dir="t" state="m"/>
    <connection from="B1B6" to="B6B5" fromLane="0" toLane="0" via=":B6_0_0" dir="r" state="M"/>
    <connection from="B1B6" to="B6C6" fromLane="0" toLane="0" via=":B6_1_0" dir="l" state="M"/>
    <connection from="B1B6" to="B6B1" fromLane="0" toLane="0" via=":B6_2_0" dir="t" state="m"/>
    <connection from="B1C1" to="C1C6" fromLane="0" toLane="0" via=":C1_8_0" dir="r" state="M"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_9_0" dir="s" state="M"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_10_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_11_0" dir="t" state="m"/>
    <connection from="B2B1" to="B1B6" fromLane="0" toLane="0" via=":B1_6_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_7_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1B2" fromLane="0" toLane="0" via=":B1_8_0" dir="t" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" dir="r" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_1_0" dir="l" state="M"/>
    <connection from="B2B3" to="B3B2" fromLane="0" toLane="0" via=":B3_2_0" dir="t" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_8_0" dir="r" state="M"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_9_0" dir="s" state="M"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_10_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_11_0" dir="t" state="m"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_7_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2B3" fromLane="0" toLane="0" via=":B2_8_0" dir="t" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_1_0" dir="l" state="M"/>
    <connection from="B3B4" to="B4B3" fromLane="0" toLane="0" via=":B4_2_0" dir="t" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_4_0" dir="r" state="M"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_5_0" dir="s" state="M"/>
    <connection from="B3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_6_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_7_0" dir="t" state="m"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3C3" fromLane="0" toLane="0" via=":B3_4_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3B4" fromLane="0" toLane="0" via=":B3_5_0" dir="t" state="m"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_6_0" dir="r" state="M"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_7_0" dir="l" state="m"/>
    <connection from="B4B5" to="B5B4" fromLane="0" toLane="0" via=":B5_8_0" dir="t" state="m"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_4_0" dir="r" state="M"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_5_0" dir="s" state="M"/>
    <connection from="B4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_6_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_7_0" dir="t" state="m"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" dir="r" state="M"/>
    <connection from="B5B4" to="B4C4" fromLane="0" toLane="0" via=":B4_4_0" dir="l" state="m"/>
    <connection from="B5B4" to="B4B5" fromLane="0" toLane="0" via=":B4_5_0" dir="t" state="m"/>
    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0" via=":B6_6_0" dir="r" state="m"/>
    <connection from="B5B6" to="B6B1" fromLane="0" toLane="0" via=":B6_7_0" dir="l" state="m"/>
    <connection from="B5B6" to="B6B5" fromLane="0" toLane="0" via=":B6_8_0" dir="t" state="m"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_0_0" dir="r" state="M"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_1_0" dir="s" state="M"/>
    <connection from="B5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_2_0" dir="l" state="m"/>
    <connection from="B5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_3_0" dir="t" state="m"/>
    <connection from="B6B1" to="B1C1" fromLane="0" toLane="0" via=":B1_3_0" dir="r" state="M"/>
    <connection from="B6B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" dir="l" state="M"/>
    <connection from="B6B1" to="B1B6" fromLane="0" toLane="0" via=":B1_5_0" dir="t" state="m"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_0_0" dir="r" state="m"/>
    <connection from="B6B5" to="B5C5" fromLane="0" toLane="0" via=":B5_1_0" dir="l" state="m"/>
    <connection from="B6B5" to="B5B6" fromLane="0" toLane="0" via=":B5_2_0" dir="t" state="m"/>
    <connection from="B6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_12_0" dir="r" state="M"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_13_0" dir="s" state="M"/>
    <connection from="B6C6" to="C6C1" fromLane="0" toLane="0" via=":C6_14_0" dir="l" state="m"/>
    <connection from="B6C6" to="C6B6" fromLane="0" toLane="0" via=":C6_15_0" dir="t" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1B6" fromLane="0" toLane="0" via=":B1_1_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_2_0" dir="t" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_4_0" dir="r" state="m"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_5_0" dir="L" state="m"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_6_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2C1" fromLane="0" toLane="0" via=":C2_7_0" dir="t" state="m"/>
    <connection from="C1C6" to="C6B6" fromLane="0" toLane="0" via=":C6_0_0" dir="r" state="m"/>
    <connection from="C1C6" to="C6C5" fromLane="0" toLane="0" via=":C6_1_0" dir="R" state="m"/>
    <connection from="C1C6" to="C6D6" fromLane="0" toLane="0" via=":C6_2_0" dir="l" state="m"/>
    <connection from="C1C6" to="C6C1" fromLane="0" toLane="0" via=":C6_3_0" dir="t" state="m"/>
    <connection from="C1D1" to="D1D6" fromLane="0" toLane="0" via=":D1_3_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_4_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_5_0" dir="t" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_2_0" dir="t" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_12_0" dir="r" state="m"/>
    <connection from="C2C1" to="C1C6" fromLane="0" toLane="0" via=":C1_13_0" dir="R" state="m"/>
    <connection from="C2C1" to="C1D1" fromLane="0" toLane="0" via=":C1_14_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1C2" fromLane="0" toLane="0" via=":C1_15_0" dir="t" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_0_0" dir="r" state="m"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_1_0" dir="L" state="m"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_2_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3C2" fromLane="0" toLane="0" via=":C3_3_0" dir="t" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_3_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_4_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_5_0" dir="t" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_6_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_7_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_8_0" dir="t" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_12_0" dir="r" state="m"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_13_0" dir="R" state="m"/>
    <connection from="C3C2" to="C2D2" fromLane="0" toLane="0" via=":C2_14_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2C3" fromLane="0" toLane="0" via=":C2_15_0" dir="t" state="m"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_0_0" dir="r" state="m"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_1_0" dir="L" state="m"/>
    <connection from="C3C4" to="C4B4" fromLane="0" toLane="0" via=":C4_2_0" dir="l" state="m"/>
    <connection from="C3C4" to="C4C3" fromLane="0" toLane="0" via=":C4_3_0" dir="t" state="m"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_3_0" dir="r" state="m"/>
    <connection from="C3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_4_0" dir="l" state="m"/>
    <connection from="C3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_5_0" dir="t" state="m"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_6_0" dir="r" state="m"/>
    <connection from="C4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_7_0" dir="l" state="m"/>
    <connection from="C4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_8_0" dir="t" state="m"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_8_0" dir="r" state="m"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_9_0" dir="R" state="m"/>
    <connection from="C4C3" to="C3D3" fromLane="0" toLane="0" via=":C3_10_0" dir="l" state="m"/>
    <connection from="C4C3" to="C3C4" fromLane="0" toLane="0" via=":C3_11_0" dir="t" state="m"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_12_0" dir="r" state="m"/>
    <connection from="C4C5" to="C5C6" fromLane="0" toLane="0" via=":C5_13_0" dir="L" state="m"/>
    <connection from="C4C5" to="C5B5" fromLane="0" toLane="0" via=":C5_14_0" dir="l" state="m"/>
    <connection from="C4C5" to="C5C4" fromLane="0" toLane="0" via=":C5_15_0" dir="t" state="m"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_3_0" dir="r" state="m"/>
    <connection from="C4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_4_0" dir="l" state="m"/>
    <connection from="C4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_5_0" dir="t" state="m"/>
    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_3_0" dir="r" state="M"/>
    <connection from="C5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_4_0" dir="l" state="M"/>
    <connection from="C5B5" to="B5C5" fromLane="0" toLane="0" via=":B5_5_0" dir="t" state="m"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_8_0" dir="r" state="m"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_9_0" dir="R" state="m"/>
    <connection from="C5C4" to="C4D4" fromLane="0" toLane="0" via=":C4_10_0" dir="l" state="m"/>
    <connection from="C5C4" to="C4C5" fromLane="0" toLane="0" via=":C4_11_0" dir="t" state="m"/>
    <connection from="C5C6" to="C6D6" fromLane="0" toLane="0" via=":C6_8_0" dir="r" state="m"/>
    <connection from="C5C6" to="C6C1" fromLane="0" toLane="0" via=":C6_9_0" dir="L" state="m"/>
    <connection from="C5C6" to="C6B6" fromLane="0" toLane="0" via=":C6_10_0" dir="l" state="m"/>
    <connection from="C5C6" to="C6C5" fromLane="0" toLane="0" via=":C6_11_0" dir="t" state="m"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_0_0" dir="r" state="m"/>
    <connection from="C5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_1_0" dir="l" state="m"/>
    <connection from="C5D5" to="D5C5" fromLane="0" toLane="0" via=":D5_2_0" dir="t" state="m"/>
    <connection from="C6B6" to="B6B1" fromLane="0" toLane="0" via=":B6_3_0" dir="r" state="M"/>
    <connection from="C6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_4_0" dir="l" state="m"/>
    <connection from="C6B6" to="B6C6" fromLane="0" toLane="0" via=":B6_5_0" dir="t" state="m"/>
    <connection from="C6C1" to="C1D1" fromLane="0" toLane="0" via=":C1_4_0" dir="r" state="m"/>
    <connection from="C6C1" to="C1C2" fromLane="0" toLane="0" via=":C1_5_0" dir="L" state="m"/>
    <connection from="C6C1" to="C1B1" fromLane="0" toLane="0" via=":C1_6_0" dir="l" state="m"/>
    <connection from="C6C1" to="C1C6" fromLane="0" toLane="0" via=":C1_7_0" dir="t" state="m"/>
    <connection from="C6C5" to="C5B5" fromLane="0" toLane="0" via=":C5_4_0" dir="r" state="m"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_5_0" dir="R" state="m"/>
    <connection from="C6C5" to="C5D5" fromLane="0" toLane="0" via=":C5_6_0" dir="l" state="m"/>
    <connection from="C6C5" to="C5C6" fromLane="0" toLane="0" via=":C5_7_0" dir="t" state="m"/>
    <connection from="C6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_6_0" dir="r" state="m"/>
    <connection from="C6D6" to="D6D1" fromLane="0" toLane="0" via=":D6_7_0" dir="l" state="m"/>
    <connection from="C6D6" to="D6C6" fromLane="0" toLane="0" via=":D6_8_0" dir="t" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="D1C1" to="C1C6" fromLane="0" toLane="0" via=":C1_2_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_3_0" dir="t" state="m"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_0_0" dir="L" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_1_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2D1" fromLane="0" toLane="0" via=":D2_2_0" dir="t" state="m"/>
    <connection from="D1D6" to="D6C6" fromLane="0" toLane="0" via=":D6_0_0" dir="r" state="M"/>
    <connection from="D1D6" to="D6D5" fromLane="0" toLane="0" via=":D6_1_0" dir="R" state="M"/>
    <connection from="D1D6" to="D6D1" fromLane="0" toLane="0" via=":D6_2_0" dir="t" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="D2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_2_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_3_0" dir="t" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_6_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D6" fromLane="0" toLane="0" via=":D1_7_0" dir="R" state="M"/>
    <connection from="D2D1" to="D1D2" fromLane="0" toLane="0" via=":D1_8_0" dir="t" state="m"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_0_0" dir="L" state="M"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_1_0" dir="l" state="m"/>
    <connection from="D2D3" to="D3D2" fromLane="0" toLane="0" via=":D3_2_0" dir="t" state="m"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_12_0" dir="r" state="M"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_13_0" dir="s" state="M"/>
    <connection from="D3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_14_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_15_0" dir="t" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_6_0" dir="r" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_7_0" dir="R" state="M"/>
    <connection from="D3D2" to="D2D3" fromLane="0" toLane="0" via=":D2_8_0" dir="t" state="m"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_0_0" dir="L" state="M"/>
    <connection from="D3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_1_0" dir="l" state="m"/>
    <connection from="D3D4" to="D4D3" fromLane="0" toLane="0" via=":D4_2_0" dir="t" state="m"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_12_0" dir="r" state="M"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_13_0" dir="s" state="M"/>
    <connection from="D4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_14_0" dir="l" state="m"/>
    <connection from="D4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_15_0" dir="t" state="m"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_6_0" dir="r" state="M"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_7_0" dir="R" state="M"/>
    <connection from="D4D3" to="D3D4" fromLane="0" toLane="0" via=":D3_8_0" dir="t" state="m"/>
    <connection from="D4D5" to="D5D6" fromLane="0" toLane="0" via=":D5_6_0" dir="L" state="M"/>
    <connection from="D4D5" to="D5C5" fromLane="0" toLane="0" via=":D5_7_0" dir="l" state="m"/>
    <connection from="D4D5" to="D5D4" fromLane="0" toLane="0" via=":D5_8_0" dir="t" state="m"/>
    <connection from="D5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_8_0" dir="r" state="M"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_9_0" dir="s" state="M"/>
    <connection from="D5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_10_0" dir="l" state="m"/>
    <connection from="D5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_11_0" dir="t" state="m"/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_6_0" dir="r" state="M"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_7_0" dir="R" state="M"/>
    <connection from="D5D4" to="D4D5" fromLane="0" toLane="0" via=":D4_8_0" dir="t" state="m"/>
    <connection from="D5D6" to="D6D1" fromLane="0" toLane="0" via=":D6_3_0" dir="L" state="M"/>
    <connection from="D5D6" to="D6C6" fromLane="0" toLane="0" via=":D6_4_0" dir="l" state="m"/>
    <connection from="D5D6" to="D6D5" fromLane="0" toLane="0" via=":D6_5_0" dir="t" state="m"/>
    <connection from="D6C6" to="C6C1" fromLane="0" toLane="0" via=":C6_4_0" dir="r" state="M"/>
    <connection from="D6C6" to="C6B6" fromLane="0" toLane="0" via=":C6_5_0" dir="s" state="M"/>
    <connection from="D6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_6_0" dir="l" state="m"/>
    <connection from="D6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_7_0" dir="t" state="m"/>
    <connection from="D6D1" to="D1D2" fromLane="0" toLane="0" via=":D1_0_0" dir="L" state="M"/>
    <connection from="D6D1" to="D1C1" fromLane="0" toLane="0" via=":D1_1_0" dir="l" state="m"/>
    <connection from="D6D1" to="D1D6" fromLane="0" toLane="0" via=":D1_2_0" dir="t" state="m"/>
    <connection from="D6D5" to="D5C5" fromLane="0" toLane="0" via=":D5_3_0" dir="r" state="M"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0" via=":D5_4_0" dir="R" state="M"/>
    <connection from="D6D5" to="D5D6" fromLane="0" toLane="0" via=":D5_5_0" dir="t" state="m"/>

    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_5" to="B1B6" fromLane="0" toLane="0" via=":B1_9_0" dir="t" state="m"/>
    <connection from=":B1_9" to="B1B6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B1_6" to="B1B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" dir="l" state="m"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_8" to="B1B2" fromLane="0" toLane="0" via=":B1_11_0" dir="t" state="m"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" via=":B2_9_0" dir="t" state="m"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" dir="l" state="m"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_8" to="B2B3" fromLane="0" toLane="0" via=":B2_11_0" dir="t" state="m"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_2" to="B3B2" fromLane="0" toLane="0" via=":B3_9_0" dir="t" state="m"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="0" toLane="0" via=":B3_10_0" dir="l" state="m"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_5" to="B3B4" fromLane="0" toLane="0" via=":B3_11_0" dir="t" state="m"/>
    <connection from=":B3_11" to="B3B4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B3_6" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_2" to="B4B3" fromLane="0" toLane="0" via=":B4_9_0" dir="t" state="m"/>
    <connection from=":B4_9" to="B4B3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="0" toLane="0" via=":B4_10_0" dir="l" state="m"/>
    <connection from=":B4_10" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_5" to="B4B5" fromLane="0" toLane="0" via=":B4_11_0" dir="t" state="m"/>
    <connection from=":B4_11" to="B4B5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B4_6" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_7" to="B4B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B5_0" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_2" to="B5B6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B5_3" to="B5B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_4" to="B5B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_5" to="B5C5" fromLane="0" toLane="0" via=":B5_9_0" dir="t" state="m"/>
    <connection from=":B5_9" to="B5C5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B5_6" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_7" to="B5B6" fromLane="0" toLane="0" via=":B5_10_0" dir="l" state="m"/>
    <connection from=":B5_10" to="B5B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_8" to="B5B4" fromLane="0" toLane="0" via=":B5_11_0" dir="t" state="m"/>
    <connection from=":B5_11" to="B5B4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B6_0" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_1" to="B6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_2" to="B6B1" fromLane="0" toLane="0" via=":B6_9_0" dir="t" state="m"/>
    <connection from=":B6_9" to="B6B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B6_3" to="B6B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_4" to="B6B5" fromLane="0" toLane="0" via=":B6_10_0" dir="l" state="m"/>
    <connection from=":B6_10" to="B6B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_5" to="B6C6" fromLane="0" toLane="0" via=":B6_11_0" dir="t" state="m"/>
    <connection from=":B6_11" to="B6C6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":B6_6" to="B6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_7" to="B6B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_8" to="B6B5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1C6" fromLane="0" toLane="0" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="0" via=":C1_17_0" dir="t" state="m"/>
    <connection from=":C1_17" to="C1D1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_4" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_7" to="C1C6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_8" to="C1C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_10" to="C1C2" fromLane="0" toLane="0" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="0" via=":C1_19_0" dir="t" state="m"/>
    <connection from=":C1_19" to="C1B1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C1_12" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1C6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C1_14" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="0" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="0" via=":C2_17_0" dir="t" state="m"/>
    <connection from=":C2_17" to="C2D2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_4" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_10" to="C2C3" fromLane="0" toLane="0" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="0" via=":C2_19_0" dir="t" state="m"/>
    <connection from=":C2_19" to="C2B2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C2_12" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2C1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C2_14" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C3_0" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C3_2" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C3_4" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_6" to="C3C4" fromLane="0" toLane="0" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_7" to="C3B3" fromLane="0" toLane="0" via=":C3_17_0" dir="t" state="m"/>
    <connection from=":C3_17" to="C3B3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C3_12" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_13" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_14" to="C3C2" fromLane="0" toLane="0" via=":C3_18_0" dir="l" state="m"/>
    <connection from=":C3_18" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_15" to="C3D3" fromLane="0" toLane="0" via=":C3_19_0" dir="t" state="m"/>
    <connection from=":C3_19" to="C3D3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_3" to="C4C3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C4_4" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_5" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_6" to="C4C5" fromLane="0" toLane="0" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_7" to="C4B4" fromLane="0" toLane="0" via=":C4_17_0" dir="t" state="m"/>
    <connection from=":C4_17" to="C4B4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C4_8" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_9" to="C4C3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C4_10" to="C4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_11" to="C4C5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C4_12" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_13" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_14" to="C4C3" fromLane="0" toLane="0" via=":C4_18_0" dir="l" state="m"/>
    <connection from=":C4_18" to="C4C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_15" to="C4D4" fromLane="0" toLane="0" via=":C4_19_0" dir="t" state="m"/>
    <connection from=":C4_19" to="C4D4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C5_0" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_2" to="C5C6" fromLane="0" toLane="0" via=":C5_16_0" dir="l" state="m"/>
    <connection from=":C5_16" to="C5C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_3" to="C5B5" fromLane="0" toLane="0" via=":C5_17_0" dir="t" state="m"/>
    <connection from=":C5_17" to="C5B5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C5_4" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_5" to="C5C4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C5_6" to="C5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_7" to="C5C6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C5_8" to="C5C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_9" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_10" to="C5C4" fromLane="0" toLane="0" via=":C5_18_0" dir="l" state="m"/>
    <connection from=":C5_18" to="C5C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_11" to="C5D5" fromLane="0" toLane="0" via=":C5_19_0" dir="t" state="m"/>
    <connection from=":C5_19" to="C5D5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C5_12" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_13" to="C5C6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C5_14" to="C5B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_15" to="C5C4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C6_0" to="C6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C6_2" to="C6D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_3" to="C6C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C6_4" to="C6C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_5" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_6" to="C6C5" fromLane="0" toLane="0" via=":C6_16_0" dir="l" state="m"/>
    <connection from=":C6_16" to="C6C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_7" to="C6D6" fromLane="0" toLane="0" via=":C6_17_0" dir="t" state="m"/>
    <connection from=":C6_17" to="C6D6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C6_8" to="C6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_9" to="C6C1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C6_10" to="C6B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_11" to="C6C5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":C6_12" to="C6C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_13" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_14" to="C6C1" fromLane="0" toLane="0" via=":C6_18_0" dir="l" state="m"/>
    <connection from=":C6_18" to="C6C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_15" to="C6B6" fromLane="0" toLane="0" via=":C6_19_0" dir="t" state="m"/>
    <connection from=":C6_19" to="C6B6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D1_0" to="D1D2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D1_1" to="D1C1" fromLane="0" toLane="0" via=":D1_9_0" dir="l" state="m"/>
    <connection from=":D1_9" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_2" to="D1D6" fromLane="0" toLane="0" via=":D1_10_0" dir="t" state="m"/>
    <connection from=":D1_10" to="D1D6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D1_3" to="D1D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D1_6" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1D6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D1_8" to="D1D2" fromLane="0" toLane="0" via=":D1_11_0" dir="t" state="m"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D2_0" to="D2D3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D2_1" to="D2C2" fromLane="0" toLane="0" via=":D2_9_0" dir="l" state="m"/>
    <connection from=":D2_9" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_2" to="D2D1" fromLane="0" toLane="0" via=":D2_10_0" dir="t" state="m"/>
    <connection from=":D2_10" to="D2D1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D2_6" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D2_8" to="D2D3" fromLane="0" toLane="0" via=":D2_11_0" dir="t" state="m"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D3_0" to="D3D4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D3_1" to="D3C3" fromLane="0" toLane="0" via=":D3_9_0" dir="l" state="m"/>
    <connection from=":D3_9" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_2" to="D3D2" fromLane="0" toLane="0" via=":D3_10_0" dir="t" state="m"/>
    <connection from=":D3_10" to="D3D2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D3_3" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D3_6" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D3_8" to="D3D4" fromLane="0" toLane="0" via=":D3_11_0" dir="t" state="m"/>
    <connection from=":D3_11" to="D3D4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D4_0" to="D4D5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D4_1" to="D4C4" fromLane="0" toLane="0" via=":D4_9_0" dir="l" state="m"/>
    <connection from=":D4_9" to="D4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_2" to="D4D3" fromLane="0" toLane="0" via=":D4_10_0" dir="t" state="m"/>
    <connection from=":D4_10" to="D4D3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D4_3" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_4" to="D4D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D4_6" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_7" to="D4D3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D4_8" to="D4D5" fromLane="0" toLane="0" via=":D4_11_0" dir="t" state="m"/>
    <connection from=":D4_11" to="D4D5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D5_0" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_2" to="D5C5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D5_3" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_4" to="D5D4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D5_5" to="D5D6" fromLane="0" toLane="0" via=":D5_9_0" dir="t" state="m"/>
    <connection from=":D5_9" to="D5D6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D5_6" to="D5D6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D5_7" to="D5C5" fromLane="0" toLane="0" via=":D5_10_0" dir="l" state="m"/>
    <connection from=":D5_10" to="D5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_8" to="D5D4" fromLane="0" toLane="0" via=":D5_11_0" dir="t" state="m"/>
    <connection from=":D5_11" to="D5D4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D6_0" to="D6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D6_2" to="D6D1" fromLane="0" toLane="0" via=":D6_9_0" dir="t" state="m"/>
    <connection from=":D6_9" to="D6D1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D6_3" to="D6D1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D6_4" to="D6C6" fromLane="0" toLane="0" via=":D6_10_0" dir="l" state="m"/>
    <connection from=":D6_10" to="D6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_5" to="D6D5" fromLane="0" toLane="0" via=":D6_11_0" dir="t" state="m"/>
    <connection from=":D6_11" to="D6D5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":D6_6" to="D6D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_7" to="D6D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_8" to="D6C6" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
