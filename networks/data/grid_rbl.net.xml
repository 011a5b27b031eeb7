<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T16:43:31.910225+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="4"/>
        <grid.length value="120"/>
    </grid_network>

    <output>
        <output-file value="/work/main/networks/data/grid_rbl.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.junctions.radius value="10"/>
        <default.junctions.type value="right_before_left"/>
    </building_defaults>

    <random_number>
        <seed value="1"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,360.00,360.00" origBoundary="0.00,0.00,360.00,360.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="8.96" length="18.06" shape="-4.80,6.40 -4.10,1.50 -2.00,-2.00 1.50,-4.10 6.40,-4.80"/>
        <lane id=":A0_0_1" index="1" speed="7.66" length="12.90" shape="-1.60,6.40 -1.10,2.90 0.40,0.40 2.90,-1.10 6.40,-1.60"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="3.90" length="2.58" shape="6.40,4.80 5.70,4.90 5.20,5.20 4.90,5.70 4.80,6.40"/>
        <lane id=":A0_2_1" index="1" speed="6.08" length="7.74" shape="6.40,1.60 4.30,1.90 2.80,2.80 1.90,4.30 1.60,6.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="32.80" shape="-4.80,136.40 -4.80,103.60"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="32.80" shape="-1.60,136.40 -1.60,103.60"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="11.24" length="29.03" shape="-1.60,136.40 -0.48,128.53 2.90,122.90 8.52,119.53 16.40,118.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="3.65" length="4.67" shape="-1.60,136.40 -0.80,135.20 0.00,134.80 0.80,135.20 1.60,136.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="9.11" length="18.71" shape="16.40,124.80 11.32,125.53 7.70,127.70 5.52,131.32 4.80,136.40"/>
        <lane id=":A1_4_1" index="1" speed="10.23" length="23.87" shape="16.40,121.60 9.92,122.52 5.30,125.30 2.52,129.93 1.60,136.40"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="11.24" length="29.03" shape="16.40,121.60 8.52,120.47 2.90,117.10 -0.47,111.47 -1.60,103.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="3.65" length="4.67" shape="16.40,121.60 15.20,120.80 14.80,120.00 15.20,119.20 16.40,118.40"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="9.11" length="18.71" shape="4.80,103.60 5.52,108.67 7.70,112.30 11.32,114.47 16.40,115.20"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="32.80" shape="4.80,103.60 4.80,136.40"/>
        <lane id=":A1_9_1" index="1" speed="13.89" length="32.80" shape="1.60,103.60 1.60,136.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="3.65" length="4.67" shape="1.60,103.60 0.80,104.80 0.00,105.20 -0.80,104.80 -1.60,103.60"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="32.80" shape="-4.80,256.40 -4.80,223.60"/>
        <lane id=":A2_0_1" index="1" speed="13.89" length="32.80" shape="-1.60,256.40 -1.60,223.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="11.24" length="29.03" shape="-1.60,256.40 -0.48,248.53 2.90,242.90 8.52,239.53 16.40,238.40"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="3.65" length="4.67" shape="-1.60,256.40 -0.80,255.20 0.00,254.80 0.80,255.20 1.60,256.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="9.11" length="18.71" shape="16.40,244.80 11.32,245.53 7.70,247.70 5.52,251.32 4.80,256.40"/>
        <lane id=":A2_4_1" index="1" speed="10.23" length="23.87" shape="16.40,241.60 9.92,242.53 5.30,245.30 2.52,249.92 1.60,256.40"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="11.24" length="29.03" shape="16.40,241.60 8.52,240.47 2.90,237.10 -0.48,231.47 -1.60,223.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="3.65" length="4.67" shape="16.40,241.60 15.20,240.80 14.80,240.00 15.20,239.20 16.40,238.40"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="9.11" length="18.71" shape="4.80,223.60 5.52,228.67 7.70,232.30 11.32,234.47 16.40,235.20"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="13.89" length="32.80" shape="4.80,223.60 4.80,256.40"/>
        <lane id=":A2_9_1" index="1" speed="13.89" length="32.80" shape="1.60,223.60 1.60,256.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="3.65" length="4.67" shape="1.60,223.60 0.80,224.80 0.00,225.20 -0.80,224.80 -1.60,223.60"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="8.96" length="18.06" shape="6.40,364.80 1.50,364.10 -2.00,362.00 -4.10,358.50 -4.80,353.60"/>
        <lane id=":A3_0_1" index="1" speed="7.66" length="12.90" shape="6.40,361.60 2.90,361.10 0.40,359.60 -1.10,357.10 -1.60,353.60"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="3.90" length="2.58" shape="4.80,353.60 4.90,354.30 5.20,354.80 5.70,355.10 6.40,355.20"/>
        <lane id=":A3_2_1" index="1" speed="6.08" length="7.74" shape="1.60,353.60 1.90,355.70 2.80,357.20 4.30,358.10 6.40,358.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="9.11" length="18.71" shape="115.20,16.40 114.47,11.32 112.30,7.70 108.68,5.52 103.60,4.80"/>
        <lane id=":B0_0_1" index="1" speed="10.23" length="23.87" shape="118.40,16.40 117.48,9.92 114.70,5.30 110.08,2.52 103.60,1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="11.24" length="29.03" shape="118.40,16.40 119.53,8.52 122.90,2.90 128.53,-0.47 136.40,-1.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="3.65" length="4.67" shape="118.40,16.40 119.20,15.20 120.00,14.80 120.80,15.20 121.60,16.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="9.11" length="18.71" shape="136.40,4.80 131.33,5.52 127.70,7.70 125.53,11.32 124.80,16.40"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="13.89" length="32.80" shape="136.40,4.80 103.60,4.80"/>
        <lane id=":B0_5_1" index="1" speed="13.89" length="32.80" shape="136.40,1.60 103.60,1.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="3.65" length="4.67" shape="136.40,1.60 135.20,0.80 134.80,0.00 135.20,-0.80 136.40,-1.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="13.89" length="32.80" shape="103.60,-4.80 136.40,-4.80"/>
        <lane id=":B0_8_1" index="1" speed="13.89" length="32.80" shape="103.60,-1.60 136.40,-1.60"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="11.24" length="29.03" shape="103.60,-1.60 111.47,-0.48 117.10,2.90 120.47,8.52 121.60,16.40"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="3.65" length="4.67" shape="103.60,-1.60 104.80,-0.80 105.20,0.00 104.80,0.80 103.60,1.60"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="9.11" length="18.71" shape="115.20,136.40 114.47,131.33 112.30,127.70 108.68,125.53 103.60,124.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="32.80" shape="115.20,136.40 115.20,103.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="32.80" shape="118.40,136.40 118.40,103.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="11.24" length="29.03" shape="118.40,136.40 119.53,128.53 122.90,122.90 128.53,119.53 136.40,118.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="3.65" length="4.67" shape="118.40,136.40 119.20,135.20 120.00,134.80 120.80,135.20 121.60,136.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="9.11" length="18.71" shape="136.40,124.80 131.33,125.53 127.70,127.70 125.53,131.32 124.80,136.40"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="13.89" length="32.80" shape="136.40,124.80 103.60,124.80"/>
        <lane id=":B1_6_1" index="1" speed="13.89" length="32.80" shape="136.40,121.60 103.60,121.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="11.24" length="29.03" shape="136.40,121.60 128.53,120.47 122.90,117.10 119.53,111.47 118.40,103.60"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="3.65" length="4.67" shape="136.40,121.60 135.20,120.80 134.80,120.00 135.20,119.20 136.40,118.40"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="9.11" length="18.71" shape="124.80,103.60 125.53,108.67 127.70,112.30 131.32,114.47 136.40,115.20"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="13.89" length="32.80" shape="124.80,103.60 124.80,136.40"/>
        <lane id=":B1_11_1" index="1" speed="13.89" length="32.80" shape="121.60,103.60 121.60,136.40"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="11.24" length="29.03" shape="121.60,103.60 120.47,111.47 117.10,117.10 111.47,120.47 103.60,121.60"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="3.65" length="4.67" shape="121.60,103.60 120.80,104.80 120.00,105.20 119.20,104.80 118.40,103.60"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.11" length="18.71" shape="103.60,115.20 108.67,114.47 112.30,112.30 114.47,108.68 115.20,103.60"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="13.89" length="32.80" shape="103.60,115.20 136.40,115.20"/>
        <lane id=":B1_16_1" index="1" speed="13.89" length="32.80" shape="103.60,118.40 136.40,118.40"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="11.24" length="29.03" shape="103.60,118.40 111.47,119.53 117.10,122.90 120.47,128.53 121.60,136.40"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="3.65" length="4.67" shape="103.60,118.40 104.80,119.20 105.20,120.00 104.80,120.80 103.60,121.60"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="9.11" length="18.71" shape="115.20,256.40 114.47,251.33 112.30,247.70 108.68,245.53 103.60,244.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="32.80" shape="115.20,256.40 115.20,223.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="32.80" shape="118.40,256.40 118.40,223.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="11.24" length="29.03" shape="118.40,256.40 119.53,248.53 122.90,242.90 128.53,239.53 136.40,238.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="3.65" length="4.67" shape="118.40,256.40 119.20,255.20 120.00,254.80 120.80,255.20 121.60,256.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="9.11" length="18.71" shape="136.40,244.80 131.33,245.53 127.70,247.70 125.53,251.32 124.80,256.40"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="13.89" length="32.80" shape="136.40,244.80 103.60,244.80"/>
        <lane id=":B2_6_1" index="1" speed="13.89" length="32.80" shape="136.40,241.60 103.60,241.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="11.24" length="29.03" shape="136.40,241.60 128.53,240.47 122.90,237.10 119.53,231.47 118.40,223.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="3.65" length="4.67" shape="136.40,241.60 135.20,240.80 134.80,240.00 135.20,239.20 136.40,238.40"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="9.11" length="18.71" shape="124.80,223.60 125.53,228.67 127.70,232.30 131.32,234.47 136.40,235.20"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="13.89" length="32.80" shape="124.80,223.60 124.80,256.40"/>
        <lane id=":B2_11_1" index="1" speed="13.89" length="32.80" shape="121.60,223.60 121.60,256.40"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="11.24" length="29.03" shape="121.60,223.60 120.47,231.47 117.10,237.10 111.47,240.47 103.60,241.60"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="3.65" length="4.67" shape="121.60,223.60 120.80,224.80 120.00,225.20 119.20,224.80 118.40,223.60"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="9.11" length="18.71" shape="103.60,235.20 108.67,234.47 112.30,232.30 114.47,228.67 115.20,223.60"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="13.89" length="32.80" shape="103.60,235.20 136.40,235.20"/>
        <lane id=":B2_16_1" index="1" speed="13.89" length="32.80" shape="103.60,238.40 136.40,238.40"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="11.24" length="29.03" shape="103.60,238.40 111.47,239.53 117.10,242.90 120.47,248.53 121.60,256.40"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="3.65" length="4.67" shape="103.60,238.40 104.80,239.20 105.20,240.00 104.80,240.80 103.60,241.60"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="13.89" length="32.80" shape="136.40,364.80 103.60,364.80"/>
        <lane id=":B3_0_1" index="1" speed="13.89" length="32.80" shape="136.40,361.60 103.60,361.60"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="11.24" length="29.03" shape="136.40,361.60 128.53,360.48 122.90,357.10 119.53,351.48 118.40,343.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="3.65" length="4.67" shape="136.40,361.60 135.20,360.80 134.80,360.00 135.20,359.20 136.40,358.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="9.11" length="18.71" shape="124.80,343.60 125.53,348.67 127.70,352.30 131.32,354.47 136.40,355.20"/>
        <lane id=":B3_4_1" index="1" speed="10.23" length="23.87" shape="121.60,343.60 122.52,350.07 125.30,354.70 129.93,357.47 136.40,358.40"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="11.24" length="29.03" shape="121.60,343.60 120.47,351.48 117.10,357.10 111.47,360.48 103.60,361.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="3.65" length="4.67" shape="121.60,343.60 120.80,344.80 120.00,345.20 119.20,344.80 118.40,343.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="9.11" length="18.71" shape="103.60,355.20 108.67,354.48 112.30,352.30 114.47,348.67 115.20,343.60"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.89" length="32.80" shape="103.60,355.20 136.40,355.20"/>
        <lane id=":B3_9_1" index="1" speed="13.89" length="32.80" shape="103.60,358.40 136.40,358.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="3.65" length="4.67" shape="103.60,358.40 104.80,359.20 105.20,360.00 104.80,360.80 103.60,361.60"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="9.11" length="18.71" shape="235.20,16.40 234.47,11.32 232.30,7.70 228.67,5.52 223.60,4.80"/>
        <lane id=":C0_0_1" index="1" speed="10.23" length="23.87" shape="238.40,16.40 237.47,9.92 234.70,5.30 230.07,2.52 223.60,1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="11.24" length="29.03" shape="238.40,16.40 239.53,8.52 242.90,2.90 248.53,-0.48 256.40,-1.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="3.65" length="4.67" shape="238.40,16.40 239.20,15.20 240.00,14.80 240.80,15.20 241.60,16.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="9.11" length="18.71" shape="256.40,4.80 251.33,5.52 247.70,7.70 245.53,11.32 244.80,16.40"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="13.89" length="32.80" shape="256.40,4.80 223.60,4.80"/>
        <lane id=":C0_5_1" index="1" speed="13.89" length="32.80" shape="256.40,1.60 223.60,1.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="3.65" length="4.67" shape="256.40,1.60 255.20,0.80 254.80,0.00 255.20,-0.80 256.40,-1.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="13.89" length="32.80" shape="223.60,-4.80 256.40,-4.80"/>
        <lane id=":C0_8_1" index="1" speed="13.89" length="32.80" shape="223.60,-1.60 256.40,-1.60"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="11.24" length="29.03" shape="223.60,-1.60 231.47,-0.48 237.10,2.90 240.47,8.52 241.60,16.40"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="3.65" length="4.67" shape="223.60,-1.60 224.80,-0.80 225.20,0.00 224.80,0.80 223.60,1.60"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="9.11" length="18.71" shape="235.20,136.40 234.47,131.33 232.30,127.70 228.67,125.53 223.60,124.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="32.80" shape="235.20,136.40 235.20,103.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="32.80" shape="238.40,136.40 238.40,103.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="11.24" length="29.03" shape="238.40,136.40 239.53,128.53 242.90,122.90 248.53,119.53 256.40,118.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="3.65" length="4.67" shape="238.40,136.40 239.20,135.20 240.00,134.80 240.80,135.20 241.60,136.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="9.11" length="18.71" shape="256.40,124.80 251.33,125.53 247.70,127.70 245.53,131.32 244.80,136.40"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="13.89" length="32.80" shape="256.40,124.80 223.60,124.80"/>
        <lane id=":C1_6_1" index="1" speed="13.89" length="32.80" shape="256.40,121.60 223.60,121.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="11.24" length="29.03" shape="256.40,121.60 248.53,120.47 242.90,117.10 239.53,111.47 238.40,103.60"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="3.65" length="4.67" shape="256.40,121.60 255.20,120.80 254.80,120.00 255.20,119.20 256.40,118.40"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="9.11" length="18.71" shape="244.80,103.60 245.53,108.67 247.70,112.30 251.32,114.47 256.40,115.20"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="13.89" length="32.80" shape="244.80,103.60 244.80,136.40"/>
        <lane id=":C1_11_1" index="1" speed="13.89" length="32.80" shape="241.60,103.60 241.60,136.40"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="11.24" length="29.03" shape="241.60,103.60 240.47,111.47 237.10,117.10 231.47,120.47 223.60,121.60"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="3.65" length="4.67" shape="241.60,103.60 240.80,104.80 240.00,105.20 239.20,104.80 238.40,103.60"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="9.11" length="18.71" shape="223.60,115.20 228.67,114.47 232.30,112.30 234.47,108.68 235.20,103.60"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="13.89" length="32.80" shape="223.60,115.20 256.40,115.20"/>
        <lane id=":C1_16_1" index="1" speed="13.89" length="32.80" shape="223.60,118.40 256.40,118.40"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="11.24" length="29.03" shape="223.60,118.40 231.47,119.53 237.10,122.90 240.47,128.53 241.60,136.40"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="3.65" length="4.67" shape="223.60,118.40 224.80,119.20 225.20,120.00 224.80,120.80 223.60,121.60"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="9.11" length="18.71" shape="235.20,256.40 234.47,251.33 232.30,247.70 228.67,245.53 223.60,244.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="32.80" shape="235.20,256.40 235.20,223.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="32.80" shape="238.40,256.40 238.40,223.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="11.24" length="29.03" shape="238.40,256.40 239.53,248.53 242.90,242.90 248.53,239.53 256.40,238.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="3.65" length="4.67" shape="238.40,256.40 239.20,255.20 240.00,254.80 240.80,255.20 241.60,256.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="9.11" length="18.71" shape="256.40,244.80 251.33,245.53 247.70,247.70 245.53,251.32 244.80,256.40"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="13.89" length="32.80" shape="256.40,244.80 223.60,244.80"/>
        <lane id=":C2_6_1" index="1" speed="13.89" length="32.80" shape="256.40,241.60 223.60,241.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="11.24" length="29.03" shape="256.40,241.60 248.53,240.47 242.90,237.10 239.53,231.47 238.40,223.60"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="3.65" length="4.67" shape="256.40,241.60 255.20,240.80 254.80,240.00 255.20,239.20 256.40,238.40"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="9.11" length="18.71" shape="244.80,223.60 245.53,228.67 247.70,232.30 251.32,234.47 256.40,235.20"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="13.89" length="32.80" shape="244.80,223.60 244.80,256.40"/>
        <lane id=":C2_11_1" index="1" speed="13.89" length="32.80" shape="241.60,223.60 241.60,256.40"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="11.24" length="29.03" shape="241.60,223.60 240.47,231.47 237.10,237.10 231.47,240.47 223.60,241.60"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="3.65" length="4.67" shape="241.60,223.60 240.80,224.80 240.00,225.20 239.20,224.80 238.40,223.60"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="9.11" length="18.71" shape="223.60,235.20 228.67,234.47 232.30,232.30 234.47,228.67 235.20,223.60"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="13.89" length="32.80" shape="223.60,235.20 256.40,235.20"/>
        <lane id=":C2_16_1" index="1" speed="13.89" length="32.80" shape="223.60,238.40 256.40,238.40"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="11.24" length="29.03" shape="223.60,238.40 231.47,239.53 237.10,242.90 240.47,248.53 241.60,256.40"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="3.65" length="4.67" shape="223.60,238.40 224.80,239.20 225.20,240.00 224.80,240.80 223.60,241.60"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="13.89" length="32.80" shape="256.40,364.80 223.60,364.80"/>
        <lane id=":C3_0_1" index="1" speed="13.89" length="32.80" shape="256.40,361.60 223.60,361.60"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="11.24" length="29.03" shape="256.40,361.60 248.53,360.48 242.90,357.10 239.53,351.48 238.40,343.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="3.65" length="4.67" shape="256.40,361.60 255.20,360.80 254.80,360.00 255.20,359.20 256.40,358.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="9.11" length="18.71" shape="244.80,343.60 245.53,348.67 247.70,352.30 251.32,354.47 256.40,355.20"/>
        <lane id=":C3_4_1" index="1" speed="10.23" length="23.87" shape="241.60,343.60 242.53,350.07 245.30,354.70 249.92,357.47 256.40,358.40"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="11.24" length="29.03" shape="241.60,343.60 240.47,351.48 237.10,357.10 231.47,360.48 223.60,361.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="3.65" length="4.67" shape="241.60,343.60 240.80,344.80 240.00,345.20 239.20,344.80 238.40,343.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="9.11" length="18.71" shape="223.60,355.20 228.67,354.48 232.30,352.30 234.47,348.67 235.20,343.60"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="13.89" length="32.80" shape="223.60,355.20 256.40,355.20"/>
        <lane id=":C3_9_1" index="1" speed="13.89" length="32.80" shape="223.60,358.40 256.40,358.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="3.65" length="4.67" shape="223.60,358.40 224.80,359.20 225.20,360.00 224.80,360.80 223.60,361.60"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="3.90" length="2.58" shape="355.20,6.40 355.10,5.70 354.80,5.20 354.30,4.90 353.60,4.80"/>
        <lane id=":D0_0_1" index="1" speed="6.08" length="7.74" shape="358.40,6.40 358.10,4.30 357.20,2.80 355.70,1.90 353.60,1.60"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="8.96" length="18.06" shape="353.60,-4.80 358.50,-4.10 362.00,-2.00 364.10,1.50 364.80,6.40"/>
        <lane id=":D0_2_1" index="1" speed="7.66" length="12.90" shape="353.60,-1.60 357.10,-1.10 359.60,0.40 361.10,2.90 361.60,6.40"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="9.11" length="18.71" shape="355.20,136.40 354.48,131.33 352.30,127.70 348.67,125.53 343.60,124.80"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="32.80" shape="355.20,136.40 355.20,103.60"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="32.80" shape="358.40,136.40 358.40,103.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="3.65" length="4.67" shape="358.40,136.40 359.20,135.20 360.00,134.80 360.80,135.20 361.60,136.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="13.89" length="32.80" shape="364.80,103.60 364.80,136.40"/>
        <lane id=":D1_4_1" index="1" speed="13.89" length="32.80" shape="361.60,103.60 361.60,136.40"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="11.24" length="29.03" shape="361.60,103.60 360.48,111.47 357.10,117.10 351.48,120.47 343.60,121.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="3.65" length="4.67" shape="361.60,103.60 360.80,104.80 360.00,105.20 359.20,104.80 358.40,103.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="9.11" length="18.71" shape="343.60,115.20 348.67,114.47 352.30,112.30 354.47,108.68 355.20,103.60"/>
        <lane id=":D1_8_1" index="1" speed="10.23" length="23.87" shape="343.60,118.40 350.07,117.48 354.70,114.70 357.47,110.08 358.40,103.60"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="11.24" length="29.03" shape="343.60,118.40 351.48,119.53 357.10,122.90 360.48,128.53 361.60,136.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="3.65" length="4.67" shape="343.60,118.40 344.80,119.20 345.20,120.00 344.80,120.80 343.60,121.60"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="9.11" length="18.71" shape="355.20,256.40 354.48,251.33 352.30,247.70 348.67,245.53 343.60,244.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="32.80" shape="355.20,256.40 355.20,223.60"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="32.80" shape="358.40,256.40 358.40,223.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="3.65" length="4.67" shape="358.40,256.40 359.20,255.20 360.00,254.80 360.80,255.20 361.60,256.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="13.89" length="32.80" shape="364.80,223.60 364.80,256.40"/>
        <lane id=":D2_4_1" index="1" speed="13.89" length="32.80" shape="361.60,223.60 361.60,256.40"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="11.24" length="29.03" shape="361.60,223.60 360.48,231.47 357.10,237.10 351.48,240.47 343.60,241.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="3.65" length="4.67" shape="361.60,223.60 360.80,224.80 360.00,225.20 359.20,224.80 358.40,223.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="9.11" length="18.71" shape="343.60,235.20 348.67,234.47 352.30,232.30 354.47,228.67 355.20,223.60"/>
        <lane id=":D2_8_1" index="1" speed="10.23" length="23.87" shape="343.60,238.40 350.07,237.47 354.70,234.70 357.47,230.07 358.40,223.60"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="11.24" length="29.03" shape="343.60,238.40 351.48,239.53 357.10,242.90 360.48,248.53 361.60,256.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="3.65" length="4.67" shape="343.60,238.40 344.80,239.20 345.20,240.00 344.80,240.80 343.60,241.60"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="8.96" length="18.06" shape="364.80,353.60 364.10,358.50 362.00,362.00 358.50,364.10 353.60,364.80"/>
        <lane id=":D3_0_1" index="1" speed="7.66" length="12.90" shape="361.60,353.60 361.10,357.10 359.60,359.60 357.10,361.10 353.60,361.60"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="3.90" length="2.58" shape="353.60,355.20 354.30,355.10 354.80,354.80 355.10,354.30 355.20,353.60"/>
        <lane id=":D3_2_1" index="1" speed="6.08" length="7.74" shape="353.60,358.40 355.70,358.10 357.20,357.20 358.10,355.70 358.40,353.60"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="97.20" shape="4.80,6.40 4.80,103.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="97.20" shape="1.60,6.40 1.60,103.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="97.20" shape="6.40,-4.80 103.60,-4.80"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="97.20" shape="6.40,-1.60 103.60,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="97.20" shape="-4.80,103.60 -4.80,6.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="97.20" shape="-1.60,103.60 -1.60,6.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="87.20" shape="4.80,136.40 4.80,223.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="87.20" shape="1.60,136.40 1.60,223.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="87.20" shape="16.40,115.20 103.60,115.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="87.20" shape="16.40,118.40 103.60,118.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="87.20" shape="-4.80,223.60 -4.80,136.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="87.20" shape="-1.60,223.60 -1.60,136.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="97.20" shape="4.80,256.40 4.80,353.60"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="97.20" shape="1.60,256.40 1.60,353.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="87.20" shape="16.40,235.20 103.60,235.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="87.20" shape="16.40,238.40 103.60,238.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="97.20" shape="-4.80,353.60 -4.80,256.40"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="97.20" shape="-1.60,353.60 -1.60,256.40"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="97.20" shape="6.40,355.20 103.60,355.20"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="97.20" shape="6.40,358.40 103.60,358.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="97.20" shape="103.60,4.80 6.40,4.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="97.20" shape="103.60,1.60 6.40,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="87.20" shape="124.80,16.40 124.80,103.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="87.20" shape="121.60,16.40 121.60,103.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="87.20" shape="136.40,-4.80 223.60,-4.80"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="87.20" shape="136.40,-1.60 223.60,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="87.20" shape="103.60,124.80 16.40,124.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="87.20" shape="103.60,121.60 16.40,121.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="87.20" shape="115.20,103.60 115.20,16.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="87.20" shape="118.40,103.60 118.40,16.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="87.20" shape="124.80,136.40 124.80,223.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="87.20" shape="121.60,136.40 121.60,223.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="87.20" shape="136.40,115.20 223.60,115.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="87.20" shape="136.40,118.40 223.60,118.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="87.20" shape="103.60,244.80 16.40,244.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="87.20" shape="103.60,241.60 16.40,241.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="87.20" shape="115.20,223.60 115.20,136.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="87.20" shape="118.40,223.60 118.40,136.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="87.20" shape="124.80,256.40 124.80,343.60"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="87.20" shape="121.60,256.40 121.60,343.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="87.20" shape="136.40,235.20 223.60,235.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="87.20" shape="136.40,238.40 223.60,238.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="97.20" shape="103.60,364.80 6.40,364.80"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="97.20" shape="103.60,361.60 6.40,361.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="87.20" shape="115.20,343.60 115.20,256.40"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="87.20" shape="118.40,343.60 118.40,256.40"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="87.20" shape="136.40,355.20 223.60,355.20"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="87.20" shape="136.40,358.40 223.60,358.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="87.20" shape="223.60,4.80 136.40,4.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="87.20" shape="223.60,1.60 136.40,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="87.20" shape="244.80,16.40 244.80,103.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="87.20" shape="241.60,16.40 241.60,103.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="97.20" shape="256.40,-4.80 353.60,-4.80"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="97.20" shape="256.40,-1.60 353.60,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="87.20" shape="223.60,124.80 136.40,124.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="87.20" shape="223.60,121.60 136.40,121.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="87.20" shape="235.20,103.60 235.20,16.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="87.20" shape="238.40,103.60 238.40,16.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="87.20" shape="244.80,136.40 244.80,223.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="87.20" shape="241.60,136.40 241.60,223.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="87.20" shape="256.40,115.20 343.60,115.20"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="87.20" shape="256.40,118.40 343.60,118.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="87.20" shape="223.60,244.80 136.40,244.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="87.20" shape="223.60,241.60 136.40,241.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="87.20" shape="235.20,223.60 235.20,136.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="87.20" shape="238.40,223.60 238.40,136.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="87.20" shape="244.80,256.40 244.80,343.60"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="87.20" shape="241.60,256.40 241.60,343.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="87.20" shape="256.40,235.20 343.60,235.20"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="87.20" shape="256.40,238.40 343.60,238.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="87.20" shape="223.60,364.80 136.40,364.80"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="87.20" shape="223.60,361.60 136.40,361.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="87.20" shape="235.20,343.60 235.20,256.40"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="87.20" shape="238.40,343.60 238.40,256.40"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="97.20" shape="256.40,355.20 353.60,355.20"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="97.20" shape="256.40,358.40 353.60,358.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="97.20" shape="353.60,4.80 256.40,4.80"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="97.20" shape="353.60,1.60 256.40,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="97.20" shape="364.80,6.40 364.80,103.60"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="97.20" shape="361.60,6.40 361.60,103.60"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="87.20" shape="343.60,124.80 256.40,124.80"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="87.20" shape="343.60,121.60 256.40,121.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="97.20" shape="355.20,103.60 355.20,6.40"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="97.20" shape="358.40,103.60 358.40,6.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="87.20" shape="364.80,136.40 364.80,223.60"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="87.20" shape="361.60,136.40 361.60,223.60"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="87.20" shape="343.60,244.80 256.40,244.80"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="87.20" shape="343.60,241.60 256.40,241.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="87.20" shape="355.20,223.60 355.20,136.40"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="87.20" shape="358.40,223.60 358.40,136.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="97.20" shape="364.80,256.40 364.80,353.60"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="97.20" shape="361.60,256.40 361.60,353.60"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="97.20" shape="353.60,364.80 256.40,364.80"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="97.20" shape="353.60,361.60 256.40,361.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="97.20" shape="355.20,353.60 355.20,256.40"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="97.20" shape="358.40,353.60 358.40,256.40"/>
    </edge>

    <junction id="A0" type="right_before_left" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-6.40,6.40 6.40,6.40 6.40,-6.40 2.49,-6.04 -0.71,-4.98 -3.20,-3.20 -4.98,-0.71 -6.04,2.49" radius="10.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="right_before_left" x="0.00" y="120.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_2_0 :A1_3_0 :A1_4_0 :A1_4_1 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_11_0" shape="-6.40,136.40 6.40,136.40 6.68,133.34 7.51,130.84 8.90,128.90 10.84,127.51 13.34,126.68 16.40,126.40 16.40,113.60 13.34,113.32 10.84,112.49 8.90,111.10 7.51,109.16 6.68,106.66 6.40,103.60 -6.40,103.60" radius="10.00">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="0"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="0"/>
        <request index="4"  response="000000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="000000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="0"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000001110000" foes="000001111100" cont="0"/>
        <request index="10" response="000001110000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="0"/>
    </junction>
    <junction id="A2" type="right_before_left" x="0.00" y="240.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_2_0 :A2_3_0 :A2_4_0 :A2_4_1 :A2_6_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_11_0" shape="-6.40,256.40 6.40,256.40 6.68,253.34 7.51,250.84 8.90,248.90 10.84,247.51 13.34,246.68 16.40,246.40 16.40,233.60 13.34,233.32 10.84,232.49 8.90,231.10 7.51,229.16 6.68,226.66 6.40,223.60 -6.40,223.60" radius="10.00">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="0"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="0"/>
        <request index="4"  response="000000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="000000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="0"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000001110000" foes="000001111100" cont="0"/>
        <request index="10" response="000001110000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="0"/>
    </junction>
    <junction id="A3" type="right_before_left" x="0.00" y="360.00" incLanes="B3A3_0 B3A3_1 A2A3_0 A2A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_2_0 :A3_2_1" shape="6.40,366.40 6.40,353.60 -6.40,353.60 -6.04,357.51 -4.98,360.71 -3.20,363.20 -0.71,364.98 2.49,366.04" radius="10.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="right_before_left" x="120.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_0_1 :B0_2_0 :B0_3_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_8_1 :B0_10_0 :B0_11_0" shape="113.60,16.40 126.40,16.40 126.68,13.34 127.51,10.84 128.90,8.90 130.84,7.51 133.34,6.68 136.40,6.40 136.40,-6.40 103.60,-6.40 103.60,6.40 106.66,6.68 109.16,7.51 111.10,8.90 112.49,10.84 113.32,13.34" radius="10.00">
        <request index="0"  response="000000000000" foes="100001100000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001100000" cont="0"/>
        <request index="2"  response="011100000000" foes="011111100000" cont="0"/>
        <request index="3"  response="010000000000" foes="010000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="5"  response="000000000111" foes="110000000111" cont="0"/>
        <request index="6"  response="000000000111" foes="110000000111" cont="0"/>
        <request index="7"  response="001100000100" foes="001100000100" cont="0"/>
        <request index="8"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="9"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="10" response="000001100000" foes="000001101100" cont="0"/>
        <request index="11" response="000001100011" foes="000001100011" cont="0"/>
    </junction>
    <junction id="B1" type="right_before_left" x="120.00" y="120.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_6_1 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_13_0 :B1_14_0 :B1_15_0 :B1_16_0 :B1_16_1 :B1_18_0 :B1_19_0" shape="113.60,136.40 126.40,136.40 126.68,133.34 127.51,130.84 128.90,128.90 130.84,127.51 133.34,126.68 136.40,126.40 136.40,113.60 133.34,113.32 130.84,112.49 128.90,111.10 127.51,109.16 126.68,106.66 126.40,103.60 113.60,103.60 113.32,106.66 112.49,109.16 111.10,111.10 109.16,112.49 106.66,113.32 103.60,113.60 103.60,126.40 106.66,126.68 109.16,127.51 111.10,128.90 112.49,130.84 113.32,133.34" radius="10.00">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01111000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01111000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01110001100000000000" foes="01110001101111000000" cont="0"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="0"/>
        <request index="5"  response="00000000000000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000000000000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000000000000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110000000000001110" foes="00110111100000001110" cont="0"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="00000000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="00000000000111000110" foes="11110000000111000110" cont="0"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="0"/>
        <request index="15" response="00000000000000000000" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000000000" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000000000" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011000000" foes="00000011100011011110" cont="0"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="0"/>
    </junction>
    <junction id="B2" type="right_before_left" x="120.00" y="240.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_13_0 :B2_14_0 :B2_15_0 :B2_16_0 :B2_16_1 :B2_18_0 :B2_19_0" shape="113.60,256.40 126.40,256.40 126.68,253.34 127.51,250.84 128.90,248.90 130.84,247.51 133.34,246.68 136.40,246.40 136.40,233.60 133.34,233.32 130.84,232.49 128.90,231.10 127.51,229.16 126.68,226.66 126.40,223.60 113.60,223.60 113.32,226.66 112.49,229.16 111.10,231.10 109.16,232.49 106.66,233.32 103.60,233.60 103.60,246.40 106.66,246.68 109.16,247.51 111.10,248.90 112.49,250.84 113.32,253.34" radius="10.00">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01111000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01111000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01110001100000000000" foes="01110001101111000000" cont="0"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="0"/>
        <request index="5"  response="00000000000000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000000000000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000000000000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110000000000001110" foes="00110111100000001110" cont="0"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="00000000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="00000000000111000110" foes="11110000000111000110" cont="0"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="0"/>
        <request index="15" response="00000000000000000000" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000000000" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000000000" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011000000" foes="00000011100011011110" cont="0"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="0"/>
    </junction>
    <junction id="B3" type="right_before_left" x="120.00" y="360.00" incLanes="C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_2_0 :B3_3_0 :B3_4_0 :B3_4_1 :B3_6_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_11_0" shape="136.40,366.40 136.40,353.60 133.34,353.32 130.84,352.49 128.90,351.10 127.51,349.16 126.68,346.66 126.40,343.60 113.60,343.60 113.32,346.66 112.49,349.16 111.10,351.10 109.16,352.49 106.66,353.32 103.60,353.60 103.60,366.40" radius="10.00">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="0"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="0"/>
        <request index="4"  response="000000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="000000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="0"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000001110000" foes="000001111100" cont="0"/>
        <request index="10" response="000001110000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="0"/>
    </junction>
    <junction id="C0" type="right_before_left" x="240.00" y="0.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_3_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_8_1 :C0_10_0 :C0_11_0" shape="233.60,16.40 246.40,16.40 246.68,13.34 247.51,10.84 248.90,8.90 250.84,7.51 253.34,6.68 256.40,6.40 256.40,-6.40 223.60,-6.40 223.60,6.40 226.66,6.68 229.16,7.51 231.10,8.90 232.49,10.84 233.32,13.34" radius="10.00">
        <request index="0"  response="000000000000" foes="100001100000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001100000" cont="0"/>
        <request index="2"  response="011100000000" foes="011111100000" cont="0"/>
        <request index="3"  response="010000000000" foes="010000000000" cont="0"/>
        <request index="4"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="5"  response="000000000111" foes="110000000111" cont="0"/>
        <request index="6"  response="000000000111" foes="110000000111" cont="0"/>
        <request index="7"  response="001100000100" foes="001100000100" cont="0"/>
        <request index="8"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="9"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="10" response="000001100000" foes="000001101100" cont="0"/>
        <request index="11" response="000001100011" foes="000001100011" cont="0"/>
    </junction>
    <junction id="C1" type="right_before_left" x="240.00" y="120.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_6_1 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_11_1 :C1_13_0 :C1_14_0 :C1_15_0 :C1_16_0 :C1_16_1 :C1_18_0 :C1_19_0" shape="233.60,136.40 246.40,136.40 246.68,133.34 247.51,130.84 248.90,128.90 250.84,127.51 253.34,126.68 256.40,126.40 256.40,113.60 253.34,113.32 250.84,112.49 248.90,111.10 247.51,109.16 246.68,106.66 246.40,103.60 233.60,103.60 233.32,106.66 232.49,109.16 231.10,111.10 229.16,112.49 226.66,113.32 223.60,113.60 223.60,126.40 226.66,126.68 229.16,127.51 231.10,128.90 232.49,130.84 233.32,133.34" radius="10.00">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01111000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01111000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01110001100000000000" foes="01110001101111000000" cont="0"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="0"/>
        <request index="5"  response="00000000000000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000000000000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000000000000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110000000000001110" foes="00110111100000001110" cont="0"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="00000000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="00000000000111000110" foes="11110000000111000110" cont="0"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="0"/>
        <request index="15" response="00000000000000000000" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000000000" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000000000" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011000000" foes="00000011100011011110" cont="0"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="0"/>
    </junction>
    <junction id="C2" type="right_before_left" x="240.00" y="240.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_6_0 :C2_6_1 :C2_8_0 :C2_9_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_13_0 :C2_14_0 :C2_15_0 :C2_16_0 :C2_16_1 :C2_18_0 :C2_19_0" shape="233.60,256.40 246.40,256.40 246.68,253.34 247.51,250.84 248.90,248.90 250.84,247.51 253.34,246.68 256.40,246.40 256.40,233.60 253.34,233.32 250.84,232.49 248.90,231.10 247.51,229.16 246.68,226.66 246.40,223.60 233.60,223.60 233.32,226.66 232.49,229.16 231.10,231.10 229.16,232.49 226.66,233.32 223.60,233.60 223.60,246.40 226.66,246.68 229.16,247.51 231.10,248.90 232.49,250.84 233.32,253.34" radius="10.00">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01111000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01111000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01110001100000000000" foes="01110001101111000000" cont="0"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="0"/>
        <request index="5"  response="00000000000000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000000000000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000000000000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110000000000001110" foes="00110111100000001110" cont="0"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="00000000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="00000000000111000110" foes="11110000000111000110" cont="0"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="0"/>
        <request index="15" response="00000000000000000000" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000000000" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000000000" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011000000" foes="00000011100011011110" cont="0"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="0"/>
    </junction>
    <junction id="C3" type="right_before_left" x="240.00" y="360.00" incLanes="D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_0_1 :C3_2_0 :C3_3_0 :C3_4_0 :C3_4_1 :C3_6_0 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_11_0" shape="256.40,366.40 256.40,353.60 253.34,353.32 250.84,352.49 248.90,351.10 247.51,349.16 246.68,346.66 246.40,343.60 233.60,343.60 233.32,346.66 232.49,349.16 231.10,351.10 229.16,352.49 226.66,353.32 223.60,353.60 223.60,366.40" radius="10.00">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="0"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="0"/>
        <request index="4"  response="000000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="000000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="0"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000001110000" foes="000001111100" cont="0"/>
        <request index="10" response="000001110000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="0"/>
    </junction>
    <junction id="D0" type="right_before_left" x="360.00" y="0.00" incLanes="D1D0_0 D1D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_0_1 :D0_2_0 :D0_2_1" shape="353.60,6.40 366.40,6.40 366.04,2.49 364.98,-0.71 363.20,-3.20 360.71,-4.98 357.51,-6.04 353.60,-6.40" radius="10.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="D1" type="right_before_left" x="360.00" y="120.00" incLanes="D2D1_0 D2D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_4_1 :D1_6_0 :D1_7_0 :D1_8_0 :D1_8_1 :D1_10_0 :D1_11_0" shape="353.60,136.40 366.40,136.40 366.40,103.60 353.60,103.60 353.32,106.66 352.49,109.16 351.10,111.10 349.16,112.49 346.66,113.32 343.60,113.60 343.60,126.40 346.66,126.68 349.16,127.51 351.10,128.90 352.49,130.84 353.32,133.34" radius="10.00">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="011100000000" foes="011111000000" cont="0"/>
        <request index="2"  response="011100000000" foes="011111000000" cont="0"/>
        <request index="3"  response="010000110000" foes="010000110000" cont="0"/>
        <request index="4"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="6"  response="000000000110" foes="110000000110" cont="0"/>
        <request index="7"  response="001100000110" foes="001100000110" cont="0"/>
        <request index="8"  response="000000000000" foes="000010000110" cont="0"/>
        <request index="9"  response="000000000000" foes="000010000110" cont="0"/>
        <request index="10" response="000001110000" foes="000001111110" cont="0"/>
        <request index="11" response="000001000000" foes="000001000000" cont="0"/>
    </junction>
    <junction id="D2" type="right_before_left" x="360.00" y="240.00" incLanes="D3D2_0 D3D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_4_1 :D2_6_0 :D2_7_0 :D2_8_0 :D2_8_1 :D2_10_0 :D2_11_0" shape="353.60,256.40 366.40,256.40 366.40,223.60 353.60,223.60 353.32,226.66 352.49,229.16 351.10,231.10 349.16,232.49 346.66,233.32 343.60,233.60 343.60,246.40 346.66,246.68 349.16,247.51 351.10,248.90 352.49,250.84 353.32,253.34" radius="10.00">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="011100000000" foes="011111000000" cont="0"/>
        <request index="2"  response="011100000000" foes="011111000000" cont="0"/>
        <request index="3"  response="010000110000" foes="010000110000" cont="0"/>
        <request index="4"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="6"  response="000000000110" foes="110000000110" cont="0"/>
        <request index="7"  response="001100000110" foes="001100000110" cont="0"/>
        <request index="8"  response="000000000000" foes="000010000110" cont="0"/>
        <request index="9"  response="000000000000" foes="000010000110" cont="0"/>
        <request index="10" response="000001110000" foes="000001111110" cont="0"/>
        <request index="11" response="000001000000" foes="000001000000" cont="0"/>
    </junction>
    <junction id="D3" type="right_before_left" x="360.00" y="360.00" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_0_1 :D3_2_0 :D3_2_1" shape="366.40,353.60 353.60,353.60 353.60,366.40 357.51,366.04 360.71,364.98 363.20,363.20 364.98,360.71 366.04,357.51" radius="10.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_9_0" dir="s" state="="/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_9_1" dir="s" state="="/>
    <connection from="A0A1" to="A1A0" fromLane="1" toLane="1" via=":A1_11_0" dir="t" state="="/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_8_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_8_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_10_0" dir="l" state="="/>
    <connection from="A0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_11_0" dir="t" state="="/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_8_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_9_0" dir="s" state="="/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_9_1" dir="s" state="="/>
    <connection from="A1A2" to="A2A1" fromLane="1" toLane="1" via=":A2_11_0" dir="t" state="="/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_15_0" dir="r" state="M"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_16_0" dir="s" state="="/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_16_1" dir="s" state="="/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_18_0" dir="l" state="="/>
    <connection from="A1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_19_0" dir="t" state="="/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" dir="l" state="="/>
    <connection from="A2A1" to="A1A2" fromLane="1" toLane="1" via=":A1_3_0" dir="t" state="="/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_2_0" dir="r" state="M"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_2_1" dir="r" state="M"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_15_0" dir="r" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_16_0" dir="s" state="="/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_16_1" dir="s" state="="/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_18_0" dir="l" state="="/>
    <connection from="A2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_19_0" dir="t" state="="/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_0" dir="l" state="="/>
    <connection from="A3A2" to="A2A3" fromLane="1" toLane="1" via=":A2_3_0" dir="t" state="="/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_8_0" dir="r" state="M"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_9_0" dir="s" state="="/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_9_1" dir="s" state="="/>
    <connection from="A3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_11_0" dir="t" state="="/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_11_0" dir="s" state="="/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_11_1" dir="s" state="="/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_13_0" dir="l" state="="/>
    <connection from="B0B1" to="B1B0" fromLane="1" toLane="1" via=":B1_14_0" dir="t" state="="/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_8_0" dir="s" state="M"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_8_1" dir="s" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_10_0" dir="l" state="="/>
    <connection from="B0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_11_0" dir="t" state="="/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_4_0" dir="r" state="M"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_4_1" dir="r" state="M"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_6_0" dir="l" state="="/>
    <connection from="B1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_7_0" dir="t" state="="/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="M"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_1" dir="r" state="M"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_2_0" dir="l" state="="/>
    <connection from="B1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_3_0" dir="t" state="="/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_11_0" dir="s" state="="/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_11_1" dir="s" state="="/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_13_0" dir="l" state="="/>
    <connection from="B1B2" to="B2B1" fromLane="1" toLane="1" via=":B2_14_0" dir="t" state="="/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_15_0" dir="r" state="M"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_16_0" dir="s" state="="/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_16_1" dir="s" state="="/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_18_0" dir="l" state="="/>
    <connection from="B1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_19_0" dir="t" state="="/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_4_0" dir="r" state="M"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_4_1" dir="r" state="M"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_6_0" dir="l" state="="/>
    <connection from="B2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_7_0" dir="t" state="="/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="="/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" dir="s" state="="/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" dir="l" state="="/>
    <connection from="B2B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" dir="t" state="="/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="M"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_4_1" dir="r" state="M"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_6_0" dir="l" state="="/>
    <connection from="B2B3" to="B3B2" fromLane="1" toLane="1" via=":B3_7_0" dir="t" state="="/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_15_0" dir="r" state="M"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_16_0" dir="s" state="="/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_16_1" dir="s" state="="/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_18_0" dir="l" state="="/>
    <connection from="B2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_19_0" dir="t" state="="/>
    <connection from="B3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" dir="l" state="M"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_1" dir="l" state="M"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="="/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" dir="s" state="="/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" dir="l" state="="/>
    <connection from="B3B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" dir="t" state="="/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_8_0" dir="r" state="M"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_9_0" dir="s" state="="/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_9_1" dir="s" state="="/>
    <connection from="B3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_11_0" dir="t" state="="/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_4_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_5_0" dir="s" state="="/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_1" dir="s" state="="/>
    <connection from="C0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_7_0" dir="t" state="="/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_10_0" dir="r" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_11_0" dir="s" state="="/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_11_1" dir="s" state="="/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_13_0" dir="l" state="="/>
    <connection from="C0C1" to="C1C0" fromLane="1" toLane="1" via=":C1_14_0" dir="t" state="="/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_2_0" dir="l" state="M"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_2_1" dir="l" state="M"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_5_0" dir="r" state="M"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_6_0" dir="s" state="="/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_6_1" dir="s" state="="/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_8_0" dir="l" state="="/>
    <connection from="C1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_9_0" dir="t" state="="/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_1" dir="r" state="M"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_2_0" dir="l" state="="/>
    <connection from="C1C0" to="C0C1" fromLane="1" toLane="1" via=":C0_3_0" dir="t" state="="/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_10_0" dir="r" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_11_0" dir="s" state="="/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_11_1" dir="s" state="="/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_13_0" dir="l" state="="/>
    <connection from="C1C2" to="C2C1" fromLane="1" toLane="1" via=":C2_14_0" dir="t" state="="/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_8_0" dir="r" state="M"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_8_1" dir="r" state="M"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_10_0" dir="l" state="="/>
    <connection from="C1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_11_0" dir="t" state="="/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_6_0" dir="s" state="="/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_6_1" dir="s" state="="/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_8_0" dir="l" state="="/>
    <connection from="C2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_9_0" dir="t" state="="/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="="/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" dir="s" state="="/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" dir="l" state="="/>
    <connection from="C2C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_0" dir="t" state="="/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_4_0" dir="r" state="M"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_4_1" dir="r" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_6_0" dir="l" state="="/>
    <connection from="C2C3" to="C3C2" fromLane="1" toLane="1" via=":C3_7_0" dir="t" state="="/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_8_0" dir="r" state="M"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_8_1" dir="r" state="M"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_10_0" dir="l" state="="/>
    <connection from="C2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_11_0" dir="t" state="="/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_0_1" dir="s" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_2_0" dir="l" state="="/>
    <connection from="C3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" dir="t" state="="/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="="/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" dir="s" state="="/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" dir="l" state="="/>
    <connection from="C3C2" to="C2C3" fromLane="1" toLane="1" via=":C2_4_0" dir="t" state="="/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_2_0" dir="r" state="M"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_2_1" dir="r" state="M"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_4_0" dir="r" state="M"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_5_0" dir="s" state="="/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_5_1" dir="s" state="="/>
    <connection from="D0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_7_0" dir="t" state="="/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_4_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_4_1" dir="s" state="M"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_6_0" dir="l" state="="/>
    <connection from="D0D1" to="D1D0" fromLane="1" toLane="1" via=":D1_7_0" dir="t" state="="/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_5_0" dir="r" state="M"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_6_0" dir="s" state="="/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_6_1" dir="s" state="="/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_8_0" dir="l" state="="/>
    <connection from="D1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_9_0" dir="t" state="="/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="M"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_1" dir="r" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_4_0" dir="s" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_4_1" dir="s" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_6_0" dir="l" state="="/>
    <connection from="D1D2" to="D2D1" fromLane="1" toLane="1" via=":D2_7_0" dir="t" state="="/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_5_0" dir="r" state="M"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_6_0" dir="s" state="="/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_6_1" dir="s" state="="/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_8_0" dir="l" state="="/>
    <connection from="D2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_9_0" dir="t" state="="/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="="/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" dir="s" state="="/>
    <connection from="D2D1" to="D1D2" fromLane="1" toLane="1" via=":D1_3_0" dir="t" state="="/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" dir="l" state="M"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_0_1" dir="l" state="M"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" dir="s" state="M"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_1" dir="s" state="M"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_2_0" dir="l" state="="/>
    <connection from="D3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_3_0" dir="t" state="="/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" dir="r" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" dir="s" state="="/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" dir="s" state="="/>
    <connection from="D3D2" to="D2D3" fromLane="1" toLane="1" via=":D2_3_0" dir="t" state="="/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_6" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_7" to="A1B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A2_6" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_7" to="A2B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_11" to="A2A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_8" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_10" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_11" to="B0A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_8" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_9" to="B1C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_13" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_14" to="B1B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_15" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_19" to="B1A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_6" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_9" to="B2C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_13" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_14" to="B2B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_18" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_19" to="B2A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_2" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B3_6" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_8" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_9" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_7" to="C0D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_8" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_8" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_10" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_11" to="C0B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_8" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_9" to="C1D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_13" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_14" to="C1C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_15" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_16" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_19" to="C1B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_9" to="C2D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_13" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_14" to="C2C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_15" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_16" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_18" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_19" to="C2B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_2" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_4" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3D3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C3_6" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_9" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_9" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D0_2" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_2" to="D0D1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_6" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_8" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_8" to="D1D0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D1_10" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_6" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_8" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_8" to="D2D1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D2_10" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":D3_2" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_2" to="D3D2" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
