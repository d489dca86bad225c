<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on Sex 18 Nov 2016 10:20:17 BRST by Netedit Version 0.25.0
<?xml version="1.0" encoding="UTF-8"?>

<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netedit.exeConfiguration.xsd">

    <input>
        <sumo-net-file value="/home/gauss/lllemos/3x3Grid/networkFiles/3x3GridTeste.net.xml"/>
    </input>

    <output>
        <output-file value="/home/gauss/lllemos/3x3Grid/networkFiles/3x3GridTeste.net.xml"/>
    </output>

    <processing>
        <no-turnarounds value="true"/>
        <offset.disable-normalization value="true"/>
        <lefthand value="false"/>
        <junctions.corner-detail value="0"/>
    </processing>

    <visualisation>
        <registry-viewport value="true"/>
    </visualisation>

</configuration>
-->

<net version="0.25" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="250.00,550.00" convBoundary="0.00,0.00,800.00,800.00" origBoundary="-250.00,-550.00,550.00,250.00" projParameter="!"/>

    <edge id=":0_0" function="internal">
        <lane id=":0_0_0" index="0" speed="13.89" length="5.00" shape="245.05,558.05 244.86,556.69 244.28,555.73 243.31,555.14 241.95,554.95"/>
    </edge>
    <edge id=":0_1" function="internal">
        <lane id=":0_1_0" index="0" speed="13.89" length="16.10" shape="245.05,558.05 245.05,553.27 245.05,550.00 245.05,546.73 245.05,541.95"/>
        <lane id=":0_1_1" index="1" speed="13.89" length="16.10" shape="248.35,558.05 248.35,553.27 248.35,550.00 248.35,546.73 248.35,541.95"/>
    </edge>
    <edge id=":0_3" function="internal">
        <lane id=":0_3_0" index="0" speed="13.89" length="6.41" shape="248.35,558.05 248.96,553.81 250.05,551.98"/>
    </edge>
    <edge id=":0_16" function="internal">
        <lane id=":0_16_0" index="0" speed="13.89" length="9.23" shape="250.05,551.98 250.77,550.77 253.81,548.96 258.05,548.35"/>
    </edge>
    <edge id=":0_4" function="internal">
        <lane id=":0_4_0" index="0" speed="13.89" length="5.00" shape="258.05,554.95 256.69,555.14 255.73,555.73 255.14,556.69 254.95,558.05"/>
    </edge>
    <edge id=":0_5" function="internal">
        <lane id=":0_5_0" index="0" speed="13.89" length="16.10" shape="258.05,554.95 253.27,554.95 250.00,554.95 246.73,554.95 241.95,554.95"/>
        <lane id=":0_5_1" index="1" speed="13.89" length="16.10" shape="258.05,551.65 253.27,551.65 250.00,551.65 246.73,551.65 241.95,551.65"/>
    </edge>
    <edge id=":0_7" function="internal">
        <lane id=":0_7_0" index="0" speed="13.89" length="6.41" shape="258.05,551.65 253.81,551.04 251.98,549.95"/>
    </edge>
    <edge id=":0_17" function="internal">
        <lane id=":0_17_0" index="0" speed="13.89" length="9.23" shape="251.98,549.95 250.78,549.22 248.96,546.19 248.35,541.95"/>
    </edge>
    <edge id=":0_8" function="internal">
        <lane id=":0_8_0" index="0" speed="13.89" length="5.00" shape="254.95,541.95 255.14,543.31 255.72,544.27 256.69,544.86 258.05,545.05"/>
    </edge>
    <edge id=":0_9" function="internal">
        <lane id=":0_9_0" index="0" speed="13.89" length="16.10" shape="254.95,541.95 254.95,546.73 254.95,550.00 254.95,553.27 254.95,558.05"/>
        <lane id=":0_9_1" index="1" speed="13.89" length="16.10" shape="251.65,541.95 251.65,546.73 251.65,550.00 251.65,553.27 251.65,558.05"/>
    </edge>
    <edge id=":0_11" function="internal">
        <lane id=":0_11_0" index="0" speed="13.89" length="6.41" shape="251.65,541.95 251.04,546.19 249.95,548.02"/>
    </edge>
    <edge id=":0_18" function="internal">
        <lane id=":0_18_0" index="0" speed="13.89" length="9.23" shape="249.95,548.02 249.23,549.23 246.19,551.04 241.95,551.65"/>
    </edge>
    <edge id=":0_12" function="internal">
        <lane id=":0_12_0" index="0" speed="13.89" length="5.00" shape="241.95,545.05 243.31,544.86 244.28,544.27 244.86,543.31 245.05,541.95"/>
    </edge>
    <edge id=":0_13" function="internal">
        <lane id=":0_13_0" index="0" speed="13.89" length="16.10" shape="241.95,545.05 246.73,545.05 250.00,545.05 253.27,545.05 258.05,545.05"/>
        <lane id=":0_13_1" index="1" speed="13.89" length="16.10" shape="241.95,548.35 246.73,548.35 250.00,548.35 253.27,548.35 258.05,548.35"/>
    </edge>
    <edge id=":0_15" function="internal">
        <lane id=":0_15_0" index="0" speed="13.89" length="6.41" shape="241.95,548.35 246.19,548.96 248.02,550.05"/>
    </edge>
    <edge id=":0_19" function="internal">
        <lane id=":0_19_0" index="0" speed="13.89" length="9.23" shape="248.02,550.05 249.22,550.78 251.04,553.81 251.65,558.05"/>
    </edge>
    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="13.89" length="5.00" shape="395.05,558.05 394.86,556.69 394.28,555.73 393.31,555.14 391.95,554.95"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" speed="13.89" length="16.10" shape="395.05,558.05 395.05,553.27 395.05,550.00 395.05,546.73 395.05,541.95"/>
        <lane id=":1_1_1" index="1" speed="13.89" length="16.10" shape="398.35,558.05 398.35,553.27 398.35,550.00 398.35,546.73 398.35,541.95"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="13.89" length="6.41" shape="398.35,558.05 398.96,553.81 400.05,551.98"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" speed="13.89" length="9.23" shape="400.05,551.98 400.78,550.77 403.81,548.96 408.05,548.35"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="13.89" length="5.00" shape="408.05,554.95 406.69,555.14 405.73,555.73 405.14,556.69 404.95,558.05"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="13.89" length="16.10" shape="408.05,554.95 403.27,554.95 400.00,554.95 396.73,554.95 391.95,554.95"/>
        <lane id=":1_5_1" index="1" speed="13.89" length="16.10" shape="408.05,551.65 403.27,551.65 400.00,551.65 396.73,551.65 391.95,551.65"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="13.89" length="6.41" shape="408.05,551.65 403.81,551.04 401.98,549.95"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" speed="13.89" length="9.23" shape="401.98,549.95 400.77,549.22 398.96,546.19 398.35,541.95"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" speed="13.89" length="5.00" shape="404.95,541.95 405.14,543.31 405.72,544.27 406.69,544.86 408.05,545.05"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" speed="13.89" length="16.10" shape="404.95,541.95 404.95,546.73 404.95,550.00 404.95,553.27 404.95,558.05"/>
        <lane id=":1_9_1" index="1" speed="13.89" length="16.10" shape="401.65,541.95 401.65,546.73 401.65,550.00 401.65,553.27 401.65,558.05"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" speed="13.89" length="6.41" shape="401.65,541.95 401.04,546.19 399.95,548.02"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" speed="13.89" length="9.23" shape="399.95,548.02 399.22,549.23 396.19,551.04 391.95,551.65"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" speed="13.89" length="5.00" shape="391.95,545.05 393.31,544.86 394.27,544.27 394.86,543.31 395.05,541.95"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" speed="13.89" length="16.10" shape="391.95,545.05 396.73,545.05 400.00,545.05 403.27,545.05 408.05,545.05"/>
        <lane id=":1_13_1" index="1" speed="13.89" length="16.10" shape="391.95,548.35 396.73,548.35 400.00,548.35 403.27,548.35 408.05,548.35"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" speed="13.89" length="6.41" shape="391.95,548.35 396.19,548.96 398.02,550.05"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" speed="13.89" length="9.23" shape="398.02,550.05 399.23,550.78 401.04,553.81 401.65,558.05"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="13.89" length="5.00" shape="545.05,558.05 544.86,556.69 544.27,555.73 543.31,555.14 541.95,554.95"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" speed="13.89" length="16.10" shape="545.05,558.05 545.05,553.27 545.05,550.00 545.05,546.73 545.05,541.95"/>
        <lane id=":2_1_1" index="1" speed="13.89" length="16.10" shape="548.35,558.05 548.35,553.27 548.35,550.00 548.35,546.73 548.35,541.95"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" speed="13.89" length="6.41" shape="548.35,558.05 548.96,553.81 550.05,551.98"/>
    </edge>
    <edge id=":2_16" function="internal">
        <lane id=":2_16_0" index="0" speed="13.89" length="9.23" shape="550.05,551.98 550.78,550.77 553.81,548.96 558.05,548.35"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" speed="13.89" length="5.00" shape="558.05,554.95 556.69,555.14 555.73,555.73 555.14,556.69 554.95,558.05"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" speed="13.89" length="16.10" shape="558.05,554.95 553.27,554.95 550.00,554.95 546.73,554.95 541.95,554.95"/>
        <lane id=":2_5_1" index="1" speed="13.89" length="16.10" shape="558.05,551.65 553.27,551.65 550.00,551.65 546.73,551.65 541.95,551.65"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" speed="13.89" length="6.41" shape="558.05,551.65 553.81,551.04 551.98,549.95"/>
    </edge>
    <edge id=":2_17" function="internal">
        <lane id=":2_17_0" index="0" speed="13.89" length="9.23" shape="551.98,549.95 550.77,549.22 548.96,546.19 548.35,541.95"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" speed="13.89" length="5.00" shape="554.95,541.95 555.14,543.31 555.73,544.27 556.69,544.86 558.05,545.05"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" speed="13.89" length="16.10" shape="554.95,541.95 554.95,546.73 554.95,550.00 554.95,553.27 554.95,558.05"/>
        <lane id=":2_9_1" index="1" speed="13.89" length="16.10" shape="551.65,541.95 551.65,546.73 551.65,550.00 551.65,553.27 551.65,558.05"/>
    </edge>
    <edge id=":2_11" function="internal">
        <lane id=":2_11_0" index="0" speed="13.89" length="6.41" shape="551.65,541.95 551.04,546.19 549.95,548.02"/>
    </edge>
    <edge id=":2_18" function="internal">
        <lane id=":2_18_0" index="0" speed="13.89" length="9.23" shape="549.95,548.02 549.22,549.23 546.19,551.04 541.95,551.65"/>
    </edge>
    <edge id=":2_12" function="internal">
        <lane id=":2_12_0" index="0" speed="13.89" length="5.00" shape="541.95,545.05 543.31,544.86 544.27,544.27 544.86,543.31 545.05,541.95"/>
    </edge>
    <edge id=":2_13" function="internal">
        <lane id=":2_13_0" index="0" speed="13.89" length="16.10" shape="541.95,545.05 546.73,545.05 550.00,545.05 553.27,545.05 558.05,545.05"/>
        <lane id=":2_13_1" index="1" speed="13.89" length="16.10" shape="541.95,548.35 546.73,548.35 550.00,548.35 553.27,548.35 558.05,548.35"/>
    </edge>
    <edge id=":2_15" function="internal">
        <lane id=":2_15_0" index="0" speed="13.89" length="6.41" shape="541.95,548.35 546.19,548.96 548.02,550.05"/>
    </edge>
    <edge id=":2_19" function="internal">
        <lane id=":2_19_0" index="0" speed="13.89" length="9.23" shape="548.02,550.05 549.23,550.78 551.04,553.81 551.65,558.05"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" speed="13.89" length="5.00" shape="245.05,408.05 244.86,406.69 244.28,405.73 243.31,405.14 241.95,404.95"/>
    </edge>
    <edge id=":3_1" function="internal">
        <lane id=":3_1_0" index="0" speed="13.89" length="16.10" shape="245.05,408.05 245.05,403.27 245.05,400.00 245.05,396.73 245.05,391.95"/>
        <lane id=":3_1_1" index="1" speed="13.89" length="16.10" shape="248.35,408.05 248.35,403.27 248.35,400.00 248.35,396.73 248.35,391.95"/>
    </edge>
    <edge id=":3_3" function="internal">
        <lane id=":3_3_0" index="0" speed="13.89" length="6.41" shape="248.35,408.05 248.96,403.81 250.05,401.98"/>
    </edge>
    <edge id=":3_16" function="internal">
        <lane id=":3_16_0" index="0" speed="13.89" length="9.23" shape="250.05,401.98 250.77,400.77 253.81,398.96 258.05,398.35"/>
    </edge>
    <edge id=":3_4" function="internal">
        <lane id=":3_4_0" index="0" speed="13.89" length="5.00" shape="258.05,404.95 256.69,405.14 255.73,405.72 255.14,406.69 254.95,408.05"/>
    </edge>
    <edge id=":3_5" function="internal">
        <lane id=":3_5_0" index="0" speed="13.89" length="16.10" shape="258.05,404.95 253.27,404.95 250.00,404.95 246.73,404.95 241.95,404.95"/>
        <lane id=":3_5_1" index="1" speed="13.89" length="16.10" shape="258.05,401.65 253.27,401.65 250.00,401.65 246.73,401.65 241.95,401.65"/>
    </edge>
    <edge id=":3_7" function="internal">
        <lane id=":3_7_0" index="0" speed="13.89" length="6.41" shape="258.05,401.65 253.81,401.04 251.98,399.95"/>
    </edge>
    <edge id=":3_17" function="internal">
        <lane id=":3_17_0" index="0" speed="13.89" length="9.23" shape="251.98,399.95 250.78,399.22 248.96,396.19 248.35,391.95"/>
    </edge>
    <edge id=":3_8" function="internal">
        <lane id=":3_8_0" index="0" speed="13.89" length="5.00" shape="254.95,391.95 255.14,393.31 255.72,394.27 256.69,394.86 258.05,395.05"/>
    </edge>
    <edge id=":3_9" function="internal">
        <lane id=":3_9_0" index="0" speed="13.89" length="16.10" shape="254.95,391.95 254.95,396.73 254.95,400.00 254.95,403.27 254.95,408.05"/>
        <lane id=":3_9_1" index="1" speed="13.89" length="16.10" shape="251.65,391.95 251.65,396.73 251.65,400.00 251.65,403.27 251.65,408.05"/>
    </edge>
    <edge id=":3_11" function="internal">
        <lane id=":3_11_0" index="0" speed="13.89" length="6.41" shape="251.65,391.95 251.04,396.19 249.95,398.02"/>
    </edge>
    <edge id=":3_18" function="internal">
        <lane id=":3_18_0" index="0" speed="13.89" length="9.23" shape="249.95,398.02 249.23,399.23 246.19,401.04 241.95,401.65"/>
    </edge>
    <edge id=":3_12" function="internal">
        <lane id=":3_12_0" index="0" speed="13.89" length="5.00" shape="241.95,395.05 243.31,394.86 244.28,394.28 244.86,393.31 245.05,391.95"/>
    </edge>
    <edge id=":3_13" function="internal">
        <lane id=":3_13_0" index="0" speed="13.89" length="16.10" shape="241.95,395.05 246.73,395.05 250.00,395.05 253.27,395.05 258.05,395.05"/>
        <lane id=":3_13_1" index="1" speed="13.89" length="16.10" shape="241.95,398.35 246.73,398.35 250.00,398.35 253.27,398.35 258.05,398.35"/>
    </edge>
    <edge id=":3_15" function="internal">
        <lane id=":3_15_0" index="0" speed="13.89" length="6.41" shape="241.95,398.35 246.19,398.96 248.02,400.05"/>
    </edge>
    <edge id=":3_19" function="internal">
        <lane id=":3_19_0" index="0" speed="13.89" length="9.23" shape="248.02,400.05 249.22,400.78 251.04,403.81 251.65,408.05"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" speed="13.89" length="5.00" shape="395.05,408.05 394.86,406.69 394.28,405.73 393.31,405.14 391.95,404.95"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" speed="13.89" length="16.10" shape="395.05,408.05 395.05,403.27 395.05,400.00 395.05,396.73 395.05,391.95"/>
        <lane id=":4_1_1" index="1" speed="13.89" length="16.10" shape="398.35,408.05 398.35,403.27 398.35,400.00 398.35,396.73 398.35,391.95"/>
    </edge>
    <edge id=":4_3" function="internal">
        <lane id=":4_3_0" index="0" speed="13.89" length="6.41" shape="398.35,408.05 398.96,403.81 400.05,401.98"/>
    </edge>
    <edge id=":4_16" function="internal">
        <lane id=":4_16_0" index="0" speed="13.89" length="9.23" shape="400.05,401.98 400.78,400.77 403.81,398.96 408.05,398.35"/>
    </edge>
    <edge id=":4_4" function="internal">
        <lane id=":4_4_0" index="0" speed="13.89" length="5.00" shape="408.05,404.95 406.69,405.14 405.73,405.72 405.14,406.69 404.95,408.05"/>
    </edge>
    <edge id=":4_5" function="internal">
        <lane id=":4_5_0" index="0" speed="13.89" length="16.10" shape="408.05,404.95 403.27,404.95 400.00,404.95 396.73,404.95 391.95,404.95"/>
        <lane id=":4_5_1" index="1" speed="13.89" length="16.10" shape="408.05,401.65 403.27,401.65 400.00,401.65 396.73,401.65 391.95,401.65"/>
    </edge>
    <edge id=":4_7" function="internal">
        <lane id=":4_7_0" index="0" speed="13.89" length="6.41" shape="408.05,401.65 403.81,401.04 401.98,399.95"/>
    </edge>
    <edge id=":4_17" function="internal">
        <lane id=":4_17_0" index="0" speed="13.89" length="9.23" shape="401.98,399.95 400.77,399.22 398.96,396.19 398.35,391.95"/>
    </edge>
    <edge id=":4_8" function="internal">
        <lane id=":4_8_0" index="0" speed="13.89" length="5.00" shape="404.95,391.95 405.14,393.31 405.72,394.27 406.69,394.86 408.05,395.05"/>
    </edge>
    <edge id=":4_9" function="internal">
        <lane id=":4_9_0" index="0" speed="13.89" length="16.10" shape="404.95,391.95 404.95,396.73 404.95,400.00 404.95,403.27 404.95,408.05"/>
        <lane id=":4_9_1" index="1" speed="13.89" length="16.10" shape="401.65,391.95 401.65,396.73 401.65,400.00 401.65,403.27 401.65,408.05"/>
    </edge>
    <edge id=":4_11" function="internal">
        <lane id=":4_11_0" index="0" speed="13.89" length="6.41" shape="401.65,391.95 401.04,396.19 399.95,398.02"/>
    </edge>
    <edge id=":4_18" function="internal">
        <lane id=":4_18_0" index="0" speed="13.89" length="9.23" shape="399.95,398.02 399.22,399.23 396.19,401.04 391.95,401.65"/>
    </edge>
    <edge id=":4_12" function="internal">
        <lane id=":4_12_0" index="0" speed="13.89" length="5.00" shape="391.95,395.05 393.31,394.86 394.27,394.28 394.86,393.31 395.05,391.95"/>
    </edge>
    <edge id=":4_13" function="internal">
        <lane id=":4_13_0" index="0" speed="13.89" length="16.10" shape="391.95,395.05 396.73,395.05 400.00,395.05 403.27,395.05 408.05,395.05"/>
        <lane id=":4_13_1" index="1" speed="13.89" length="16.10" shape="391.95,398.35 396.73,398.35 400.00,398.35 403.27,398.35 408.05,398.35"/>
    </edge>
    <edge id=":4_15" function="internal">
        <lane id=":4_15_0" index="0" speed="13.89" length="6.41" shape="391.95,398.35 396.19,398.96 398.02,400.05"/>
    </edge>
    <edge id=":4_19" function="internal">
        <lane id=":4_19_0" index="0" speed="13.89" length="9.23" shape="398.02,400.05 399.23,400.78 401.04,403.81 401.65,408.05"/>
    </edge>
    <edge id=":5_0" function="internal">
        <lane id=":5_0_0" index="0" speed="13.89" length="5.00" shape="545.05,408.05 544.86,406.69 544.27,405.73 543.31,405.14 541.95,404.95"/>
    </edge>
    <edge id=":5_1" function="internal">
        <lane id=":5_1_0" index="0" speed="13.89" length="16.10" shape="545.05,408.05 545.05,403.27 545.05,400.00 545.05,396.73 545.05,391.95"/>
        <lane id=":5_1_1" index="1" speed="13.89" length="16.10" shape="548.35,408.05 548.35,403.27 548.35,400.00 548.35,396.73 548.35,391.95"/>
    </edge>
    <edge id=":5_3" function="internal">
        <lane id=":5_3_0" index="0" speed="13.89" length="6.41" shape="548.35,408.05 548.96,403.81 550.05,401.98"/>
    </edge>
    <edge id=":5_16" function="internal">
        <lane id=":5_16_0" index="0" speed="13.89" length="9.23" shape="550.05,401.98 550.78,400.77 553.81,398.96 558.05,398.35"/>
    </edge>
    <edge id=":5_4" function="internal">
        <lane id=":5_4_0" index="0" speed="13.89" length="5.00" shape="558.05,404.95 556.69,405.14 555.73,405.72 555.14,406.69 554.95,408.05"/>
    </edge>
    <edge id=":5_5" function="internal">
        <lane id=":5_5_0" index="0" speed="13.89" length="16.10" shape="558.05,404.95 553.27,404.95 550.00,404.95 546.73,404.95 541.95,404.95"/>
        <lane id=":5_5_1" index="1" speed="13.89" length="16.10" shape="558.05,401.65 553.27,401.65 550.00,401.65 546.73,401.65 541.95,401.65"/>
    </edge>
    <edge id=":5_7" function="internal">
        <lane id=":5_7_0" index="0" speed="13.89" length="6.41" shape="558.05,401.65 553.81,401.04 551.98,399.95"/>
    </edge>
    <edge id=":5_17" function="internal">
        <lane id=":5_17_0" index="0" speed="13.89" length="9.23" shape="551.98,399.95 550.77,399.22 548.96,396.19 548.35,391.95"/>
    </edge>
    <edge id=":5_8" function="internal">
        <lane id=":5_8_0" index="0" speed="13.89" length="5.00" shape="554.95,391.95 555.14,393.31 555.73,394.27 556.69,394.86 558.05,395.05"/>
    </edge>
    <edge id=":5_9" function="internal">
        <lane id=":5_9_0" index="0" speed="13.89" length="16.10" shape="554.95,391.95 554.95,396.73 554.95,400.00 554.95,403.27 554.95,408.05"/>
        <lane id=":5_9_1" index="1" speed="13.89" length="16.10" shape="551.65,391.95 551.65,396.73 551.65,400.00 551.65,403.27 551.65,408.05"/>
    </edge>
    <edge id=":5_11" function="internal">
        <lane id=":5_11_0" index="0" speed="13.89" length="6.41" shape="551.65,391.95 551.04,396.19 549.95,398.02"/>
    </edge>
    <edge id=":5_18" function="internal">
        <lane id=":5_18_0" index="0" speed="13.89" length="9.23" shape="549.95,398.02 549.22,399.23 546.19,401.04 541.95,401.65"/>
    </edge>
    <edge id=":5_12" function="internal">
        <lane id=":5_12_0" index="0" speed="13.89" length="5.00" shape="541.95,395.05 543.31,394.86 544.27,394.28 544.86,393.31 545.05,391.95"/>
    </edge>
    <edge id=":5_13" function="internal">
        <lane id=":5_13_0" index="0" speed="13.89" length="16.10" shape="541.95,395.05 546.73,395.05 550.00,395.05 553.27,395.05 558.05,395.05"/>
        <lane id=":5_13_1" index="1" speed="13.89" length="16.10" shape="541.95,398.35 546.73,398.35 550.00,398.35 553.27,398.35 558.05,398.35"/>
    </edge>
    <edge id=":5_15" function="internal">
        <lane id=":5_15_0" index="0" speed="13.89" length="6.41" shape="541.95,398.35 546.19,398.96 548.02,400.05"/>
    </edge>
    <edge id=":5_19" function="internal">
        <lane id=":5_19_0" index="0" speed="13.89" length="9.23" shape="548.02,400.05 549.23,400.78 551.04,403.81 551.65,408.05"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" speed="13.89" length="5.00" shape="245.05,258.05 244.86,256.69 244.28,255.73 243.31,255.14 241.95,254.95"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" speed="13.89" length="16.10" shape="245.05,258.05 245.05,253.27 245.05,250.00 245.05,246.73 245.05,241.95"/>
        <lane id=":6_1_1" index="1" speed="13.89" length="16.10" shape="248.35,258.05 248.35,253.27 248.35,250.00 248.35,246.73 248.35,241.95"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" speed="13.89" length="6.41" shape="248.35,258.05 248.96,253.81 250.05,251.98"/>
    </edge>
    <edge id=":6_16" function="internal">
        <lane id=":6_16_0" index="0" speed="13.89" length="9.23" shape="250.05,251.98 250.77,250.78 253.81,248.96 258.05,248.35"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" speed="13.89" length="5.00" shape="258.05,254.95 256.69,255.14 255.73,255.72 255.14,256.69 254.95,258.05"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" speed="13.89" length="16.10" shape="258.05,254.95 253.27,254.95 250.00,254.95 246.73,254.95 241.95,254.95"/>
        <lane id=":6_5_1" index="1" speed="13.89" length="16.10" shape="258.05,251.65 253.27,251.65 250.00,251.65 246.73,251.65 241.95,251.65"/>
    </edge>
    <edge id=":6_7" function="internal">
        <lane id=":6_7_0" index="0" speed="13.89" length="6.41" shape="258.05,251.65 253.81,251.04 251.98,249.95"/>
    </edge>
    <edge id=":6_17" function="internal">
        <lane id=":6_17_0" index="0" speed="13.89" length="9.23" shape="251.98,249.95 250.78,249.23 248.96,246.19 248.35,241.95"/>
    </edge>
    <edge id=":6_8" function="internal">
        <lane id=":6_8_0" index="0" speed="13.89" length="5.00" shape="254.95,241.95 255.14,243.31 255.72,244.28 256.69,244.86 258.05,245.05"/>
    </edge>
    <edge id=":6_9" function="internal">
        <lane id=":6_9_0" index="0" speed="13.89" length="16.10" shape="254.95,241.95 254.95,246.73 254.95,250.00 254.95,253.27 254.95,258.05"/>
        <lane id=":6_9_1" index="1" speed="13.89" length="16.10" shape="251.65,241.95 251.65,246.73 251.65,250.00 251.65,253.27 251.65,258.05"/>
    </edge>
    <edge id=":6_11" function="internal">
        <lane id=":6_11_0" index="0" speed="13.89" length="6.41" shape="251.65,241.95 251.04,246.19 249.95,248.02"/>
    </edge>
    <edge id=":6_18" function="internal">
        <lane id=":6_18_0" index="0" speed="13.89" length="9.23" shape="249.95,248.02 249.23,249.22 246.19,251.04 241.95,251.65"/>
    </edge>
    <edge id=":6_12" function="internal">
        <lane id=":6_12_0" index="0" speed="13.89" length="5.00" shape="241.95,245.05 243.31,244.86 244.28,244.28 244.86,243.31 245.05,241.95"/>
    </edge>
    <edge id=":6_13" function="internal">
        <lane id=":6_13_0" index="0" speed="13.89" length="16.10" shape="241.95,245.05 246.73,245.05 250.00,245.05 253.27,245.05 258.05,245.05"/>
        <lane id=":6_13_1" index="1" speed="13.89" length="16.10" shape="241.95,248.35 246.73,248.35 250.00,248.35 253.27,248.35 258.05,248.35"/>
    </edge>
    <edge id=":6_15" function="internal">
        <lane id=":6_15_0" index="0" speed="13.89" length="6.41" shape="241.95,248.35 246.19,248.96 248.02,250.05"/>
    </edge>
    <edge id=":6_19" function="internal">
        <lane id=":6_19_0" index="0" speed="13.89" length="9.23" shape="248.02,250.05 249.22,250.77 251.04,253.81 251.65,258.05"/>
    </edge>
    <edge id=":7_0" function="internal">
        <lane id=":7_0_0" index="0" speed="13.89" length="5.00" shape="395.05,258.05 394.86,256.69 394.28,255.73 393.31,255.14 391.95,254.95"/>
    </edge>
    <edge id=":7_1" function="internal">
        <lane id=":7_1_0" index="0" speed="13.89" length="16.10" shape="395.05,258.05 395.05,253.27 395.05,250.00 395.05,246.73 395.05,241.95"/>
        <lane id=":7_1_1" index="1" speed="13.89" length="16.10" shape="398.35,258.05 398.35,253.27 398.35,250.00 398.35,246.73 398.35,241.95"/>
    </edge>
    <edge id=":7_3" function="internal">
        <lane id=":7_3_0" index="0" speed="13.89" length="6.41" shape="398.35,258.05 398.96,253.81 400.05,251.98"/>
    </edge>
    <edge id=":7_16" function="internal">
        <lane id=":7_16_0" index="0" speed="13.89" length="9.23" shape="400.05,251.98 400.78,250.78 403.81,248.96 408.05,248.35"/>
    </edge>
    <edge id=":7_4" function="internal">
        <lane id=":7_4_0" index="0" speed="13.89" length="5.00" shape="408.05,254.95 406.69,255.14 405.73,255.72 405.14,256.69 404.95,258.05"/>
    </edge>
    <edge id=":7_5" function="internal">
        <lane id=":7_5_0" index="0" speed="13.89" length="16.10" shape="408.05,254.95 403.27,254.95 400.00,254.95 396.73,254.95 391.95,254.95"/>
        <lane id=":7_5_1" index="1" speed="13.89" length="16.10" shape="408.05,251.65 403.27,251.65 400.00,251.65 396.73,251.65 391.95,251.65"/>
    </edge>
    <edge id=":7_7" function="internal">
        <lane id=":7_7_0" index="0" speed="13.89" length="6.41" shape="408.05,251.65 403.81,251.04 401.98,249.95"/>
    </edge>
    <edge id=":7_17" function="internal">
        <lane id=":7_17_0" index="0" speed="13.89" length="9.23" shape="401.98,249.95 400.77,249.23 398.96,246.19 398.35,241.95"/>
    </edge>
    <edge id=":7_8" function="internal">
        <lane id=":7_8_0" index="0" speed="13.89" length="5.00" shape="404.95,241.95 405.14,243.31 405.72,244.28 406.69,244.86 408.05,245.05"/>
    </edge>
    <edge id=":7_9" function="internal">
        <lane id=":7_9_0" index="0" speed="13.89" length="16.10" shape="404.95,241.95 404.95,246.73 404.95,250.00 404.95,253.27 404.95,258.05"/>
        <lane id=":7_9_1" index="1" speed="13.89" length="16.10" shape="401.65,241.95 401.65,246.73 401.65,250.00 401.65,253.27 401.65,258.05"/>
    </edge>
    <edge id=":7_11" function="internal">
        <lane id=":7_11_0" index="0" speed="13.89" length="6.41" shape="401.65,241.95 401.04,246.19 399.95,248.02"/>
    </edge>
    <edge id=":7_18" function="internal">
        <lane id=":7_18_0" index="0" speed="13.89" length="9.23" shape="399.95,248.02 399.22,249.22 396.19,251.04 391.95,251.65"/>
    </edge>
    <edge id=":7_12" function="internal">
        <lane id=":7_12_0" index="0" speed="13.89" length="5.00" shape="391.95,245.05 393.31,244.86 394.27,244.28 394.86,243.31 395.05,241.95"/>
    </edge>
    <edge id=":7_13" function="internal">
        <lane id=":7_13_0" index="0" speed="13.89" length="16.10" shape="391.95,245.05 396.73,245.05 400.00,245.05 403.27,245.05 408.05,245.05"/>
        <lane id=":7_13_1" index="1" speed="13.89" length="16.10" shape="391.95,248.35 396.73,248.35 400.00,248.35 403.27,248.35 408.05,248.35"/>
    </edge>
    <edge id=":7_15" function="internal">
        <lane id=":7_15_0" index="0" speed="13.89" length="6.41" shape="391.95,248.35 396.19,248.96 398.02,250.05"/>
    </edge>
    <edge id=":7_19" function="internal">
        <lane id=":7_19_0" index="0" speed="13.89" length="9.23" shape="398.02,250.05 399.23,250.77 401.04,253.81 401.65,258.05"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" speed="13.89" length="5.00" shape="545.05,258.05 544.86,256.69 544.27,255.73 543.31,255.14 541.95,254.95"/>
    </edge>
    <edge id=":8_1" function="internal">
        <lane id=":8_1_0" index="0" speed="13.89" length="16.10" shape="545.05,258.05 545.05,253.27 545.05,250.00 545.05,246.73 545.05,241.95"/>
        <lane id=":8_1_1" index="1" speed="13.89" length="16.10" shape="548.35,258.05 548.35,253.27 548.35,250.00 548.35,246.73 548.35,241.95"/>
    </edge>
    <edge id=":8_3" function="internal">
        <lane id=":8_3_0" index="0" speed="13.89" length="6.41" shape="548.35,258.05 548.96,253.81 550.05,251.98"/>
    </edge>
    <edge id=":8_16" function="internal">
        <lane id=":8_16_0" index="0" speed="13.89" length="9.23" shape="550.05,251.98 550.78,250.78 553.81,248.96 558.05,248.35"/>
    </edge>
    <edge id=":8_4" function="internal">
        <lane id=":8_4_0" index="0" speed="13.89" length="5.00" shape="558.05,254.95 556.69,255.14 555.73,255.72 555.14,256.69 554.95,258.05"/>
    </edge>
    <edge id=":8_5" function="internal">
        <lane id=":8_5_0" index="0" speed="13.89" length="16.10" shape="558.05,254.95 553.27,254.95 550.00,254.95 546.73,254.95 541.95,254.95"/>
        <lane id=":8_5_1" index="1" speed="13.89" length="16.10" shape="558.05,251.65 553.27,251.65 550.00,251.65 546.73,251.65 541.95,251.65"/>
    </edge>
    <edge id=":8_7" function="internal">
        <lane id=":8_7_0" index="0" speed="13.89" length="6.41" shape="558.05,251.65 553.81,251.04 551.98,249.95"/>
    </edge>
    <edge id=":8_17" function="internal">
        <lane id=":8_17_0" index="0" speed="13.89" length="9.23" shape="551.98,249.95 550.77,249.23 548.96,246.19 548.35,241.95"/>
    </edge>
    <edge id=":8_8" function="internal">
        <lane id=":8_8_0" index="0" speed="13.89" length="5.00" shape="554.95,241.95 555.14,243.31 555.73,244.28 556.69,244.86 558.05,245.05"/>
    </edge>
    <edge id=":8_9" function="internal">
        <lane id=":8_9_0" index="0" speed="13.89" length="16.10" shape="554.95,241.95 554.95,246.73 554.95,250.00 554.95,253.27 554.95,258.05"/>
        <lane id=":8_9_1" index="1" speed="13.89" length="16.10" shape="551.65,241.95 551.65,246.73 551.65,250.00 551.65,253.27 551.65,258.05"/>
    </edge>
    <edge id=":8_11" function="internal">
        <lane id=":8_11_0" index="0" speed="13.89" length="6.41" shape="551.65,241.95 551.04,246.19 549.95,248.02"/>
    </edge>
    <edge id=":8_18" function="internal">
        <lane id=":8_18_0" index="0" speed="13.89" length="9.23" shape="549.95,248.02 549.22,249.22 546.19,251.04 541.95,251.65"/>
    </edge>
    <edge id=":8_12" function="internal">
        <lane id=":8_12_0" index="0" speed="13.89" length="5.00" shape="541.95,245.05 543.31,244.86 544.27,244.28 544.86,243.31 545.05,241.95"/>
    </edge>
    <edge id=":8_13" function="internal">
        <lane id=":8_13_0" index="0" speed="13.89" length="16.10" shape="541.95,245.05 546.73,245.05 550.00,245.05 553.27,245.05 558.05,245.05"/>
        <lane id=":8_13_1" index="1" speed="13.89" length="16.10" shape="541.95,248.35 546.73,248.35 550.00,248.35 553.27,248.35 558.05,248.35"/>
    </edge>
    <edge id=":8_15" function="internal">
        <lane id=":8_15_0" index="0" speed="13.89" length="6.41" shape="541.95,248.35 546.19,248.96 548.02,250.05"/>
    </edge>
    <edge id=":8_19" function="internal">
        <lane id=":8_19_0" index="0" speed="13.89" length="9.23" shape="548.02,250.05 549.23,250.77 551.04,253.81 551.65,258.05"/>
    </edge>

    <edge id="0Ei" from="1" to="0" priority="3">
        <lane id="0Ei_0" index="0" speed="13.89" length="133.90" shape="391.95,554.95 258.05,554.95"/>
        <lane id="0Ei_1" index="1" speed="13.89" length="133.90" shape="391.95,551.65 258.05,551.65"/>
    </edge>
    <edge id="0Ni" from="15" to="0" priority="3">
        <lane id="0Ni_0" index="0" speed="13.89" length="241.95" shape="245.05,800.00 245.05,558.05"/>
        <lane id="0Ni_1" index="1" speed="13.89" length="241.95" shape="248.35,800.00 248.35,558.05"/>
    </edge>
    <edge id="0No" from="0" to="15" priority="3">
        <lane id="0No_0" index="0" speed="13.89" length="241.95" shape="254.95,558.05 254.95,800.00"/>
        <lane id="0No_1" index="1" speed="13.89" length="241.95" shape="251.65,558.05 251.65,800.00"/>
    </edge>
    <edge id="0Si" from="3" to="0" priority="3">
        <lane id="0Si_0" index="0" speed="13.89" length="133.90" shape="254.95,408.05 254.95,541.95"/>
        <lane id="0Si_1" index="1" speed="13.89" length="133.90" shape="251.65,408.05 251.65,541.95"/>
    </edge>
    <edge id="0Wi" from="14" to="0" priority="3">
        <lane id="0Wi_0" index="0" speed="13.89" length="241.95" shape="0.00,545.05 241.95,545.05"/>
        <lane id="0Wi_1" index="1" speed="13.89" length="241.95" shape="0.00,548.35 241.95,548.35"/>
    </edge>
    <edge id="0Wo" from="0" to="14" priority="3">
        <lane id="0Wo_0" index="0" speed="13.89" length="241.95" shape="241.95,554.95 0.00,554.95"/>
        <lane id="0Wo_1" index="1" speed="13.89" length="241.95" shape="241.95,551.65 0.00,551.65"/>
    </edge>
    <edge id="1Ei" from="2" to="1" priority="3">
        <lane id="1Ei_0" index="0" speed="13.89" length="133.90" shape="541.95,554.95 408.05,554.95"/>
        <lane id="1Ei_1" index="1" speed="13.89" length="133.90" shape="541.95,551.65 408.05,551.65"/>
    </edge>
    <edge id="1Ni" from="16" to="1" priority="3">
        <lane id="1Ni_0" index="0" speed="13.89" length="241.95" shape="395.05,800.00 395.05,558.05"/>
        <lane id="1Ni_1" index="1" speed="13.89" length="241.95" shape="398.35,800.00 398.35,558.05"/>
    </edge>
    <edge id="1No" from="1" to="16" priority="3">
        <lane id="1No_0" index="0" speed="13.89" length="241.95" shape="404.95,558.05 404.95,800.00"/>
        <lane id="1No_1" index="1" speed="13.89" length="241.95" shape="401.65,558.05 401.65,800.00"/>
    </edge>
    <edge id="1Si" from="4" to="1" priority="3">
        <lane id="1Si_0" index="0" speed="13.89" length="133.90" shape="404.95,408.05 404.95,541.95"/>
        <lane id="1Si_1" index="1" speed="13.89" length="133.90" shape="401.65,408.05 401.65,541.95"/>
    </edge>
    <edge id="1Wi" from="0" to="1" priority="3">
        <lane id="1Wi_0" index="0" speed="13.89" length="133.90" shape="258.05,545.05 391.95,545.05"/>
        <lane id="1Wi_1" index="1" speed="13.89" length="133.90" shape="258.05,548.35 391.95,548.35"/>
    </edge>
    <edge id="2Ei" from="18" to="2" priority="3">
        <lane id="2Ei_0" index="0" speed="13.89" length="241.95" shape="800.00,554.95 558.05,554.95"/>
        <lane id="2Ei_1" index="1" speed="13.89" length="241.95" shape="800.00,551.65 558.05,551.65"/>
    </edge>
    <edge id="2Eo" from="2" to="18" priority="3">
        <lane id="2Eo_0" index="0" speed="13.89" length="241.95" shape="558.05,545.05 800.00,545.05"/>
        <lane id="2Eo_1" index="1" speed="13.89" length="241.95" shape="558.05,548.35 800.00,548.35"/>
    </edge>
    <edge id="2Ni" from="17" to="2" priority="3">
        <lane id="2Ni_0" index="0" speed="13.89" length="241.95" shape="545.05,800.00 545.05,558.05"/>
        <lane id="2Ni_1" index="1" speed="13.89" length="241.95" shape="548.35,800.00 548.35,558.05"/>
    </edge>
    <edge id="2No" from="2" to="17" priority="3">
        <lane id="2No_0" index="0" speed="13.89" length="241.95" shape="554.95,558.05 554.95,800.00"/>
        <lane id="2No_1" index="1" speed="13.89" length="241.95" shape="551.65,558.05 551.65,800.00"/>
    </edge>
    <edge id="2Si" from="5" to="2" priority="3">
        <lane id="2Si_0" index="0" speed="13.89" length="133.90" shape="554.95,408.05 554.95,541.95"/>
        <lane id="2Si_1" index="1" speed="13.89" length="133.90" shape="551.65,408.05 551.65,541.95"/>
    </edge>
    <edge id="2Wi" from="1" to="2" priority="3">
        <lane id="2Wi_0" index="0" speed="13.89" length="133.90" shape="408.05,545.05 541.95,545.05"/>
        <lane id="2Wi_1" index="1" speed="13.89" length="133.90" shape="408.05,548.35 541.95,548.35"/>
    </edge>
    <edge id="3Ei" from="4" to="3" priority="3">
        <lane id="3Ei_0" index="0" speed="13.89" length="133.90" shape="391.95,404.95 258.05,404.95"/>
        <lane id="3Ei_1" index="1" speed="13.89" length="133.90" shape="391.95,401.65 258.05,401.65"/>
    </edge>
    <edge id="3Ni" from="0" to="3" priority="3">
        <lane id="3Ni_0" index="0" speed="13.89" length="133.90" shape="245.05,541.95 245.05,408.05"/>
        <lane id="3Ni_1" index="1" speed="13.89" length="133.90" shape="248.35,541.95 248.35,408.05"/>
    </edge>
    <edge id="3Si" from="6" to="3" priority="3">
        <lane id="3Si_0" index="0" speed="13.89" length="133.90" shape="254.95,258.05 254.95,391.95"/>
        <lane id="3Si_1" index="1" speed="13.89" length="133.90" shape="251.65,258.05 251.65,391.95"/>
    </edge>
    <edge id="3Wi" from="13" to="3" priority="3">
        <lane id="3Wi_0" index="0" speed="13.89" length="241.95" shape="0.00,395.05 241.95,395.05"/>
        <lane id="3Wi_1" index="1" speed="13.89" length="241.95" shape="0.00,398.35 241.95,398.35"/>
    </edge>
    <edge id="3Wo" from="3" to="13" priority="3">
        <lane id="3Wo_0" index="0" speed="13.89" length="241.95" shape="241.95,404.95 0.00,404.95"/>
        <lane id="3Wo_1" index="1" speed="13.89" length="241.95" shape="241.95,401.65 0.00,401.65"/>
    </edge>
    <edge id="4Ei" from="5" to="4" priority="3">
        <lane id="4Ei_0" index="0" speed="13.89" length="133.90" shape="541.95,404.95 408.05,404.95"/>
        <lane id="4Ei_1" index="1" speed="13.89" length="133.90" shape="541.95,401.65 408.05,401.65"/>
    </edge>
    <edge id="4Ni" from="1" to="4" priority="3">
        <lane id="4Ni_0" index="0" speed="13.89" length="133.90" shape="395.05,541.95 395.05,408.05"/>
        <lane id="4Ni_1" index="1" speed="13.89" length="133.90" shape="398.35,541.95 398.35,408.05"/>
    </edge>
    <edge id="4Si" from="7" to="4" priority="3">
        <lane id="4Si_0" index="0" speed="13.89" length="133.90" shape="404.95,258.05 404.95,391.95"/>
        <lane id="4Si_1" index="1" speed="13.89" length="133.90" shape="401.65,258.05 401.65,391.95"/>
    </edge>
    <edge id="4Wi" from="3" to="4" priority="3">
        <lane id="4Wi_0" index="0" speed="13.89" length="133.90" shape="258.05,395.05 391.95,395.05"/>
        <lane id="4Wi_1" index="1" speed="13.89" length="133.90" shape="258.05,398.35 391.95,398.35"/>
    </edge>
    <edge id="5Ei" from="19" to="5" priority="3">
        <lane id="5Ei_0" index="0" speed="13.89" length="241.95" shape="800.00,404.95 558.05,404.95"/>
        <lane id="5Ei_1" index="1" speed="13.89" length="241.95" shape="800.00,401.65 558.05,401.65"/>
    </edge>
    <edge id="5Eo" from="5" to="19" priority="3">
        <lane id="5Eo_0" index="0" speed="13.89" length="241.95" shape="558.05,395.05 800.00,395.05"/>
        <lane id="5Eo_1" index="1" speed="13.89" length="241.95" shape="558.05,398.35 800.00,398.35"/>
    </edge>
    <edge id="5Ni" from="2" to="5" priority="3">
        <lane id="5Ni_0" index="0" speed="13.89" length="133.90" shape="545.05,541.95 545.05,408.05"/>
        <lane id="5Ni_1" index="1" speed="13.89" length="133.90" shape="548.35,541.95 548.35,408.05"/>
    </edge>
    <edge id="5Si" from="8" to="5" priority="3">
        <lane id="5Si_0" index="0" speed="13.89" length="133.90" shape="554.95,258.05 554.95,391.95"/>
        <lane id="5Si_1" index="1" speed="13.89" length="133.90" shape="551.65,258.05 551.65,391.95"/>
    </edge>
    <edge id="5Wi" from="4" to="5" priority="3">
        <lane id="5Wi_0" index="0" speed="13.89" length="133.90" shape="408.05,395.05 541.95,395.05"/>
        <lane id="5Wi_1" index="1" speed="13.89" length="133.90" shape="408.05,398.35 541.95,398.35"/>
    </edge>
    <edge id="6Ei" from="7" to="6" priority="3">
        <lane id="6Ei_0" index="0" speed="13.89" length="133.90" shape="391.95,254.95 258.05,254.95"/>
        <lane id="6Ei_1" index="1" speed="13.89" length="133.90" shape="391.95,251.65 258.05,251.65"/>
    </edge>
    <edge id="6Ni" from="3" to="6" priority="3">
        <lane id="6Ni_0" index="0" speed="13.89" length="133.90" shape="245.05,391.95 245.05,258.05"/>
        <lane id="6Ni_1" index="1" speed="13.89" length="133.90" shape="248.35,391.95 248.35,258.05"/>
    </edge>
    <edge id="6Si" from="11" to="6" priority="3">
        <lane id="6Si_0" index="0" speed="13.89" length="241.95" shape="254.95,0.00 254.95,241.95"/>
        <lane id="6Si_1" index="1" speed="13.89" length="241.95" shape="251.65,0.00 251.65,241.95"/>
    </edge>
    <edge id="6So" from="6" to="11" priority="3">
        <lane id="6So_0" index="0" speed="13.89" length="241.95" shape="245.05,241.95 245.05,0.00"/>
        <lane id="6So_1" index="1" speed="13.89" length="241.95" shape="248.35,241.95 248.35,0.00"/>
    </edge>
    <edge id="6Wi" from="12" to="6" priority="3">
        <lane id="6Wi_0" index="0" speed="13.89" length="241.95" shape="0.00,245.05 241.95,245.05"/>
        <lane id="6Wi_1" index="1" speed="13.89" length="241.95" shape="0.00,248.35 241.95,248.35"/>
    </edge>
    <edge id="6Wo" from="6" to="12" priority="3">
        <lane id="6Wo_0" index="0" speed="13.89" length="241.95" shape="241.95,254.95 0.00,254.95"/>
        <lane id="6Wo_1" index="1" speed="13.89" length="241.95" shape="241.95,251.65 0.00,251.65"/>
    </edge>
    <edge id="7Ei" from="8" to="7" priority="3">
        <lane id="7Ei_0" index="0" speed="13.89" length="133.90" shape="541.95,254.95 408.05,254.95"/>
        <lane id="7Ei_1" index="1" speed="13.89" length="133.90" shape="541.95,251.65 408.05,251.65"/>
    </edge>
    <edge id="7Ni" from="4" to="7" priority="3">
        <lane id="7Ni_0" index="0" speed="13.89" length="133.90" shape="395.05,391.95 395.05,258.05"/>
        <lane id="7Ni_1" index="1" speed="13.89" length="133.90" shape="398.35,391.95 398.35,258.05"/>
    </edge>
    <edge id="7Si" from="10" to="7" priority="3">
        <lane id="7Si_0" index="0" speed="13.89" length="241.95" shape="404.95,0.00 404.95,241.95"/>
        <lane id="7Si_1" index="1" speed="13.89" length="241.95" shape="401.65,0.00 401.65,241.95"/>
    </edge>
    <edge id="7So" from="7" to="10" priority="3">
        <lane id="7So_0" index="0" speed="13.89" length="241.95" shape="395.05,241.95 395.05,0.00"/>
        <lane id="7So_1" index="1" speed="13.89" length="241.95" shape="398.35,241.95 398.35,0.00"/>
    </edge>
    <edge id="7Wi" from="6" to="7" priority="3">
        <lane id="7Wi_0" index="0" speed="13.89" length="133.90" shape="258.05,245.05 391.95,245.05"/>
        <lane id="7Wi_1" index="1" speed="13.89" length="133.90" shape="258.05,248.35 391.95,248.35"/>
    </edge>
    <edge id="8Ei" from="20" to="8" priority="3">
        <lane id="8Ei_0" index="0" speed="13.89" length="241.95" shape="800.00,254.95 558.05,254.95"/>
        <lane id="8Ei_1" index="1" speed="13.89" length="241.95" shape="800.00,251.65 558.05,251.65"/>
    </edge>
    <edge id="8Eo" from="8" to="20" priority="3">
        <lane id="8Eo_0" index="0" speed="13.89" length="241.95" shape="558.05,245.05 800.00,245.05"/>
        <lane id="8Eo_1" index="1" speed="13.89" length="241.95" shape="558.05,248.35 800.00,248.35"/>
    </edge>
    <edge id="8Ni" from="5" to="8" priority="3">
        <lane id="8Ni_0" index="0" speed="13.89" length="133.90" shape="545.05,391.95 545.05,258.05"/>
        <lane id="8Ni_1" index="1" speed="13.89" length="133.90" shape="548.35,391.95 548.35,258.05"/>
    </edge>
    <edge id="8Si" from="9" to="8" priority="3">
        <lane id="8Si_0" index="0" speed="13.89" length="241.95" shape="554.95,0.00 554.95,241.95"/>
        <lane id="8Si_1" index="1" speed="13.89" length="241.95" shape="551.65,0.00 551.65,241.95"/>
    </edge>
    <edge id="8So" from="8" to="9" priority="3">
        <lane id="8So_0" index="0" speed="13.89" length="241.95" shape="545.05,241.95 545.05,0.00"/>
        <lane id="8So_1" index="1" speed="13.89" length="241.95" shape="548.35,241.95 548.35,0.00"/>
    </edge>
    <edge id="8Wi" from="7" to="8" priority="3">
        <lane id="8Wi_0" index="0" speed="13.89" length="133.90" shape="408.05,245.05 541.95,245.05"/>
        <lane id="8Wi_1" index="1" speed="13.89" length="133.90" shape="408.05,248.35 541.95,248.35"/>
    </edge>



    <tlLogic id="0" type="static" programID="0" offset="0">
        <phase duration="24" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2" state="YYYYrrrrYYYYrrrr"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2" state="rrrrYYYYrrrrYYYY"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="24" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2" state="YYYYrrrrYYYYrrrr"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2" state="rrrrYYYYrrrrYYYY"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="2" type="static" programID="0" offset="0">
        <phase duration="24" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2" state="YYYYrrrrYYYYrrrr"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2" state="rrrrYYYYrrrrYYYY"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="3" type="static" programID="0" offset="0">
        <phase duration="24" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2" state="YYYYrrrrYYYYrrrr"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2" state="rrrrYYYYrrrrYYYY"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="4" type="static" programID="0" offset="0">
        <phase duration="24" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2" state="YYYYrrrrYYYYrrrr"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2" state="rrrrYYYYrrrrYYYY"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="5" type="static" programID="0" offset="0">
        <phase duration="24" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2" state="YYYYrrrrYYYYrrrr"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2" state="rrrrYYYYrrrrYYYY"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="6" type="static" programID="0" offset="0">
        <phase duration="24" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2" state="YYYYrrrrYYYYrrrr"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2" state="rrrrYYYYrrrrYYYY"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="7" type="static" programID="0" offset="0">
        <phase duration="24" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2" state="YYYYrrrrYYYYrrrr"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2" state="rrrrYYYYrrrrYYYY"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="8" type="static" programID="0" offset="0">
        <phase duration="24" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="2" state="YYYYrrrrYYYYrrrr"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="2" state="rrrrYYYYrrrrYYYY"/>
        <phase duration="1" state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="0" type="traffic_light" x="250.00" y="550.00" incLanes="0Ni_0 0Ni_1 0Ei_0 0Ei_1 0Si_0 0Si_1 0Wi_0 0Wi_1" intLanes=":0_0_0 :0_1_0 :0_1_1 :0_16_0 :0_4_0 :0_5_0 :0_5_1 :0_17_0 :0_8_0 :0_9_0 :0_9_1 :0_18_0 :0_12_0 :0_13_0 :0_13_1 :0_19_0" shape="243.45,558.05 256.55,558.05 258.05,556.55 258.05,543.45 256.55,541.95 243.45,541.95 241.95,543.45 241.95,556.55">
        <request index="0" response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3" response="0000011100000000" foes="1110011111100000" cont="1"/>
        <request index="4" response="0000011000000000" foes="1000011000000000" cont="0"/>
        <request index="5" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7" response="0111111000001110" foes="0111111000001110" cont="1"/>
        <request index="8" response="0000000000000000" foes="0110000000001000" cont="0"/>
        <request index="9" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000111" foes="1110000011100111" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000010000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="1"/>
    </junction>
    <junction id="1" type="traffic_light" x="400.00" y="550.00" incLanes="1Ni_0 1Ni_1 1Ei_0 1Ei_1 1Si_0 1Si_1 1Wi_0 1Wi_1" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_16_0 :1_4_0 :1_5_0 :1_5_1 :1_17_0 :1_8_0 :1_9_0 :1_9_1 :1_18_0 :1_12_0 :1_13_0 :1_13_1 :1_19_0" shape="393.45,558.05 406.55,558.05 408.05,556.55 408.05,543.45 406.55,541.95 393.45,541.95 391.95,543.45 391.95,556.55">
        <request index="0" response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3" response="0000011100000000" foes="1110011111100000" cont="1"/>
        <request index="4" response="0000011000000000" foes="1000011000000000" cont="0"/>
        <request index="5" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7" response="0111111000001110" foes="0111111000001110" cont="1"/>
        <request index="8" response="0000000000000000" foes="0110000000001000" cont="0"/>
        <request index="9" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000111" foes="1110000011100111" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000010000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="1"/>
    </junction>
    <junction id="10" type="unregulated" x="400.00" y="0.00" incLanes="7So_0 7So_1" intLanes="" shape="400.05,0.00 406.55,0.00 393.45,0.00 399.95,0.00"/>
    <junction id="11" type="unregulated" x="250.00" y="0.00" incLanes="6So_0 6So_1" intLanes="" shape="250.05,0.00 256.55,0.00 243.45,0.00 249.95,0.00"/>
    <junction id="12" type="unregulated" x="0.00" y="250.00" incLanes="6Wo_0 6Wo_1" intLanes="" shape="0.00,249.95 0.00,243.45 0.00,256.55 0.00,250.05"/>
    <junction id="13" type="unregulated" x="0.00" y="400.00" incLanes="3Wo_0 3Wo_1" intLanes="" shape="0.00,399.95 0.00,393.45 0.00,406.55 0.00,400.05"/>
    <junction id="14" type="unregulated" x="0.00" y="550.00" incLanes="0Wo_0 0Wo_1" intLanes="" shape="0.00,549.95 0.00,543.45 0.00,556.55 0.00,550.05"/>
    <junction id="15" type="unregulated" x="250.00" y="800.00" incLanes="0No_0 0No_1" intLanes="" shape="249.95,800.00 243.45,800.00 256.55,800.00 250.05,800.00"/>
    <junction id="16" type="unregulated" x="400.00" y="800.00" incLanes="1No_0 1No_1" intLanes="" shape="399.95,800.00 393.45,800.00 406.55,800.00 400.05,800.00"/>
    <junction id="17" type="unregulated" x="550.00" y="800.00" incLanes="2No_0 2No_1" intLanes="" shape="549.95,800.00 543.45,800.00 556.55,800.00 550.05,800.00"/>
    <junction id="18" type="unregulated" x="800.00" y="550.00" incLanes="2Eo_0 2Eo_1" intLanes="" shape="800.00,550.05 800.00,556.55 800.00,543.45 800.00,549.95"/>
    <junction id="19" type="unregulated" x="800.00" y="400.00" incLanes="5Eo_0 5Eo_1" intLanes="" shape="800.00,400.05 800.00,406.55 800.00,393.45 800.00,399.95"/>
    <junction id="2" type="traffic_light" x="550.00" y="550.00" incLanes="2Ni_0 2Ni_1 2Ei_0 2Ei_1 2Si_0 2Si_1 2Wi_0 2Wi_1" intLanes=":2_0_0 :2_1_0 :2_1_1 :2_16_0 :2_4_0 :2_5_0 :2_5_1 :2_17_0 :2_8_0 :2_9_0 :2_9_1 :2_18_0 :2_12_0 :2_13_0 :2_13_1 :2_19_0" shape="543.45,558.05 556.55,558.05 558.05,556.55 558.05,543.45 556.55,541.95 543.45,541.95 541.95,543.45 541.95,556.55">
        <request index="0" response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3" response="0000011100000000" foes="1110011111100000" cont="1"/>
        <request index="4" response="0000011000000000" foes="1000011000000000" cont="0"/>
        <request index="5" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7" response="0111111000001110" foes="0111111000001110" cont="1"/>
        <request index="8" response="0000000000000000" foes="0110000000001000" cont="0"/>
        <request index="9" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000111" foes="1110000011100111" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000010000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="1"/>
    </junction>
    <junction id="20" type="unregulated" x="800.00" y="250.00" incLanes="8Eo_0 8Eo_1" intLanes="" shape="800.00,250.05 800.00,256.55 800.00,243.45 800.00,249.95"/>
    <junction id="3" type="traffic_light" x="250.00" y="400.00" incLanes="3Ni_0 3Ni_1 3Ei_0 3Ei_1 3Si_0 3Si_1 3Wi_0 3Wi_1" intLanes=":3_0_0 :3_1_0 :3_1_1 :3_16_0 :3_4_0 :3_5_0 :3_5_1 :3_17_0 :3_8_0 :3_9_0 :3_9_1 :3_18_0 :3_12_0 :3_13_0 :3_13_1 :3_19_0" shape="243.45,408.05 256.55,408.05 258.05,406.55 258.05,393.45 256.55,391.95 243.45,391.95 241.95,393.45 241.95,406.55">
        <request index="0" response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3" response="0000011100000000" foes="1110011111100000" cont="1"/>
        <request index="4" response="0000011000000000" foes="1000011000000000" cont="0"/>
        <request index="5" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7" response="0111111000001110" foes="0111111000001110" cont="1"/>
        <request index="8" response="0000000000000000" foes="0110000000001000" cont="0"/>
        <request index="9" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000111" foes="1110000011100111" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000010000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="1"/>
    </junction>
    <junction id="4" type="traffic_light" x="400.00" y="400.00" incLanes="4Ni_0 4Ni_1 4Ei_0 4Ei_1 4Si_0 4Si_1 4Wi_0 4Wi_1" intLanes=":4_0_0 :4_1_0 :4_1_1 :4_16_0 :4_4_0 :4_5_0 :4_5_1 :4_17_0 :4_8_0 :4_9_0 :4_9_1 :4_18_0 :4_12_0 :4_13_0 :4_13_1 :4_19_0" shape="393.45,408.05 406.55,408.05 408.05,406.55 408.05,393.45 406.55,391.95 393.45,391.95 391.95,393.45 391.95,406.55">
        <request index="0" response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3" response="0000011100000000" foes="1110011111100000" cont="1"/>
        <request index="4" response="0000011000000000" foes="1000011000000000" cont="0"/>
        <request index="5" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7" response="0111111000001110" foes="0111111000001110" cont="1"/>
        <request index="8" response="0000000000000000" foes="0110000000001000" cont="0"/>
        <request index="9" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000111" foes="1110000011100111" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000010000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="1"/>
    </junction>
    <junction id="5" type="traffic_light" x="550.00" y="400.00" incLanes="5Ni_0 5Ni_1 5Ei_0 5Ei_1 5Si_0 5Si_1 5Wi_0 5Wi_1" intLanes=":5_0_0 :5_1_0 :5_1_1 :5_16_0 :5_4_0 :5_5_0 :5_5_1 :5_17_0 :5_8_0 :5_9_0 :5_9_1 :5_18_0 :5_12_0 :5_13_0 :5_13_1 :5_19_0" shape="543.45,408.05 556.55,408.05 558.05,406.55 558.05,393.45 556.55,391.95 543.45,391.95 541.95,393.45 541.95,406.55">
        <request index="0" response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3" response="0000011100000000" foes="1110011111100000" cont="1"/>
        <request index="4" response="0000011000000000" foes="1000011000000000" cont="0"/>
        <request index="5" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7" response="0111111000001110" foes="0111111000001110" cont="1"/>
        <request index="8" response="0000000000000000" foes="0110000000001000" cont="0"/>
        <request index="9" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000111" foes="1110000011100111" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000010000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="1"/>
    </junction>
    <junction id="6" type="traffic_light" x="250.00" y="250.00" incLanes="6Ni_0 6Ni_1 6Ei_0 6Ei_1 6Si_0 6Si_1 6Wi_0 6Wi_1" intLanes=":6_0_0 :6_1_0 :6_1_1 :6_16_0 :6_4_0 :6_5_0 :6_5_1 :6_17_0 :6_8_0 :6_9_0 :6_9_1 :6_18_0 :6_12_0 :6_13_0 :6_13_1 :6_19_0" shape="243.45,258.05 256.55,258.05 258.05,256.55 258.05,243.45 256.55,241.95 243.45,241.95 241.95,243.45 241.95,256.55">
        <request index="0" response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3" response="0000011100000000" foes="1110011111100000" cont="1"/>
        <request index="4" response="0000011000000000" foes="1000011000000000" cont="0"/>
        <request index="5" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7" response="0111111000001110" foes="0111111000001110" cont="1"/>
        <request index="8" response="0000000000000000" foes="0110000000001000" cont="0"/>
        <request index="9" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000111" foes="1110000011100111" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000010000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="1"/>
    </junction>
    <junction id="7" type="traffic_light" x="400.00" y="250.00" incLanes="7Ni_0 7Ni_1 7Ei_0 7Ei_1 7Si_0 7Si_1 7Wi_0 7Wi_1" intLanes=":7_0_0 :7_1_0 :7_1_1 :7_16_0 :7_4_0 :7_5_0 :7_5_1 :7_17_0 :7_8_0 :7_9_0 :7_9_1 :7_18_0 :7_12_0 :7_13_0 :7_13_1 :7_19_0" shape="393.45,258.05 406.55,258.05 408.05,256.55 408.05,243.45 406.55,241.95 393.45,241.95 391.95,243.45 391.95,256.55">
        <request index="0" response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3" response="0000011100000000" foes="1110011111100000" cont="1"/>
        <request index="4" response="0000011000000000" foes="1000011000000000" cont="0"/>
        <request index="5" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7" response="0111111000001110" foes="0111111000001110" cont="1"/>
        <request index="8" response="0000000000000000" foes="0110000000001000" cont="0"/>
        <request index="9" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000111" foes="1110000011100111" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000010000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="1"/>
    </junction>
    <junction id="8" type="traffic_light" x="550.00" y="250.00" incLanes="8Ni_0 8Ni_1 8Ei_0 8Ei_1 8Si_0 8Si_1 8Wi_0 8Wi_1" intLanes=":8_0_0 :8_1_0 :8_1_1 :8_16_0 :8_4_0 :8_5_0 :8_5_1 :8_17_0 :8_8_0 :8_9_0 :8_9_1 :8_18_0 :8_12_0 :8_13_0 :8_13_1 :8_19_0" shape="543.45,258.05 556.55,258.05 558.05,256.55 558.05,243.45 556.55,241.95 543.45,241.95 541.95,243.45 541.95,256.55">
        <request index="0" response="0000000000000000" foes="0000100001100000" cont="0"/>
        <request index="1" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2" response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3" response="0000011100000000" foes="1110011111100000" cont="1"/>
        <request index="4" response="0000011000000000" foes="1000011000000000" cont="0"/>
        <request index="5" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6" response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7" response="0111111000001110" foes="0111111000001110" cont="1"/>
        <request index="8" response="0000000000000000" foes="0110000000001000" cont="0"/>
        <request index="9" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000111" foes="1110000011100111" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000010000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001111110" foes="0000111001111110" cont="1"/>
    </junction>
    <junction id="9" type="unregulated" x="550.00" y="0.00" incLanes="8So_0 8So_1" intLanes="" shape="550.05,0.00 556.55,0.00 543.45,0.00 549.95,0.00"/>

    <junction id=":0_16_0" type="internal" x="250.05" y="551.98" incLanes=":0_3_0 0Si_0 0Si_1" intLanes=":0_5_0 :0_5_1 :0_7_0 :0_8_0 :0_9_0 :0_9_1 :0_13_0 :0_13_1 :0_15_0"/>
    <junction id=":0_17_0" type="internal" x="251.98" y="549.95" incLanes=":0_7_0 0Wi_0 0Wi_1" intLanes=":0_1_0 :0_1_1 :0_3_0 :0_9_0 :0_9_1 :0_11_0 :0_12_0 :0_13_0 :0_13_1"/>
    <junction id=":0_18_0" type="internal" x="249.95" y="548.02" incLanes=":0_11_0 0Ni_0 0Ni_1" intLanes=":0_0_0 :0_1_0 :0_1_1 :0_5_0 :0_5_1 :0_7_0 :0_13_0 :0_13_1 :0_15_0"/>
    <junction id=":0_19_0" type="internal" x="248.02" y="550.05" incLanes=":0_15_0 0Ei_0 0Ei_1" intLanes=":0_1_0 :0_1_1 :0_3_0 :0_4_0 :0_5_0 :0_5_1 :0_9_0 :0_9_1 :0_11_0"/>
    <junction id=":1_16_0" type="internal" x="400.05" y="551.98" incLanes=":1_3_0 1Si_0 1Si_1" intLanes=":1_5_0 :1_5_1 :1_7_0 :1_8_0 :1_9_0 :1_9_1 :1_13_0 :1_13_1 :1_15_0"/>
    <junction id=":1_17_0" type="internal" x="401.98" y="549.95" incLanes=":1_7_0 1Wi_0 1Wi_1" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_9_0 :1_9_1 :1_11_0 :1_12_0 :1_13_0 :1_13_1"/>
    <junction id=":1_18_0" type="internal" x="399.95" y="548.02" incLanes=":1_11_0 1Ni_0 1Ni_1" intLanes=":1_0_0 :1_1_0 :1_1_1 :1_5_0 :1_5_1 :1_7_0 :1_13_0 :1_13_1 :1_15_0"/>
    <junction id=":1_19_0" type="internal" x="398.02" y="550.05" incLanes=":1_15_0 1Ei_0 1Ei_1" intLanes=":1_1_0 :1_1_1 :1_3_0 :1_4_0 :1_5_0 :1_5_1 :1_9_0 :1_9_1 :1_11_0"/>
    <junction id=":2_16_0" type="internal" x="550.05" y="551.98" incLanes=":2_3_0 2Si_0 2Si_1" intLanes=":2_5_0 :2_5_1 :2_7_0 :2_8_0 :2_9_0 :2_9_1 :2_13_0 :2_13_1 :2_15_0"/>
    <junction id=":2_17_0" type="internal" x="551.98" y="549.95" incLanes=":2_7_0 2Wi_0 2Wi_1" intLanes=":2_1_0 :2_1_1 :2_3_0 :2_9_0 :2_9_1 :2_11_0 :2_12_0 :2_13_0 :2_13_1"/>
    <junction id=":2_18_0" type="internal" x="549.95" y="548.02" incLanes=":2_11_0 2Ni_0 2Ni_1" intLanes=":2_0_0 :2_1_0 :2_1_1 :2_5_0 :2_5_1 :2_7_0 :2_13_0 :2_13_1 :2_15_0"/>
    <junction id=":2_19_0" type="internal" x="548.02" y="550.05" incLanes=":2_15_0 2Ei_0 2Ei_1" intLanes=":2_1_0 :2_1_1 :2_3_0 :2_4_0 :2_5_0 :2_5_1 :2_9_0 :2_9_1 :2_11_0"/>
    <junction id=":3_16_0" type="internal" x="250.05" y="401.98" incLanes=":3_3_0 3Si_0 3Si_1" intLanes=":3_5_0 :3_5_1 :3_7_0 :3_8_0 :3_9_0 :3_9_1 :3_13_0 :3_13_1 :3_15_0"/>
    <junction id=":3_17_0" type="internal" x="251.98" y="399.95" incLanes=":3_7_0 3Wi_0 3Wi_1" intLanes=":3_1_0 :3_1_1 :3_3_0 :3_9_0 :3_9_1 :3_11_0 :3_12_0 :3_13_0 :3_13_1"/>
    <junction id=":3_18_0" type="internal" x="249.95" y="398.02" incLanes=":3_11_0 3Ni_0 3Ni_1" intLanes=":3_0_0 :3_1_0 :3_1_1 :3_5_0 :3_5_1 :3_7_0 :3_13_0 :3_13_1 :3_15_0"/>
    <junction id=":3_19_0" type="internal" x="248.02" y="400.05" incLanes=":3_15_0 3Ei_0 3Ei_1" intLanes=":3_1_0 :3_1_1 :3_3_0 :3_4_0 :3_5_0 :3_5_1 :3_9_0 :3_9_1 :3_11_0"/>
    <junction id=":4_16_0" type="internal" x="400.05" y="401.98" incLanes=":4_3_0 4Si_0 4Si_1" intLanes=":4_5_0 :4_5_1 :4_7_0 :4_8_0 :4_9_0 :4_9_1 :4_13_0 :4_13_1 :4_15_0"/>
    <junction id=":4_17_0" type="internal" x="401.98" y="399.95" incLanes=":4_7_0 4Wi_0 4Wi_1" intLanes=":4_1_0 :4_1_1 :4_3_0 :4_9_0 :4_9_1 :4_11_0 :4_12_0 :4_13_0 :4_13_1"/>
    <junction id=":4_18_0" type="internal" x="399.95" y="398.02" incLanes=":4_11_0 4Ni_0 4Ni_1" intLanes=":4_0_0 :4_1_0 :4_1_1 :4_5_0 :4_5_1 :4_7_0 :4_13_0 :4_13_1 :4_15_0"/>
    <junction id=":4_19_0" type="internal" x="398.02" y="400.05" incLanes=":4_15_0 4Ei_0 4Ei_1" intLanes=":4_1_0 :4_1_1 :4_3_0 :4_4_0 :4_5_0 :4_5_1 :4_9_0 :4_9_1 :4_11_0"/>
    <junction id=":5_16_0" type="internal" x="550.05" y="401.98" incLanes=":5_3_0 5Si_0 5Si_1" intLanes=":5_5_0 :5_5_1 :5_7_0 :5_8_0 :5_9_0 :5_9_1 :5_13_0 :5_13_1 :5_15_0"/>
    <junction id=":5_17_0" type="internal" x="551.98" y="399.95" incLanes=":5_7_0 5Wi_0 5Wi_1" intLanes=":5_1_0 :5_1_1 :5_3_0 :5_9_0 :5_9_1 :5_11_0 :5_12_0 :5_13_0 :5_13_1"/>
    <junction id=":5_18_0" type="internal" x="549.95" y="398.02" incLanes=":5_11_0 5Ni_0 5Ni_1" intLanes=":5_0_0 :5_1_0 :5_1_1 :5_5_0 :5_5_1 :5_7_0 :5_13_0 :5_13_1 :5_15_0"/>
    <junction id=":5_19_0" type="internal" x="548.02" y="400.05" incLanes=":5_15_0 5Ei_0 5Ei_1" intLanes=":5_1_0 :5_1_1 :5_3_0 :5_4_0 :5_5_0 :5_5_1 :5_9_0 :5_9_1 :5_11_0"/>
    <junction id=":6_16_0" type="internal" x="250.05" y="251.98" incLanes=":6_3_0 6Si_0 6Si_1" intLanes=":6_5_0 :6_5_1 :6_7_0 :6_8_0 :6_9_0 :6_9_1 :6_13_0 :6_13_1 :6_15_0"/>
    <junction id=":6_17_0" type="internal" x="251.98" y="249.95" incLanes=":6_7_0 6Wi_0 6Wi_1" intLanes=":6_1_0 :6_1_1 :6_3_0 :6_9_0 :6_9_1 :6_11_0 :6_12_0 :6_13_0 :6_13_1"/>
    <junction id=":6_18_0" type="internal" x="249.95" y="248.02" incLanes=":6_11_0 6Ni_0 6Ni_1" intLanes=":6_0_0 :6_1_0 :6_1_1 :6_5_0 :6_5_1 :6_7_0 :6_13_0 :6_13_1 :6_15_0"/>
    <junction id=":6_19_0" type="internal" x="248.02" y="250.05" incLanes=":6_15_0 6Ei_0 6Ei_1" intLanes=":6_1_0 :6_1_1 :6_3_0 :6_4_0 :6_5_0 :6_5_1 :6_9_0 :6_9_1 :6_11_0"/>
    <junction id=":7_16_0" type="internal" x="400.05" y="251.98" incLanes=":7_3_0 7Si_0 7Si_1" intLanes=":7_5_0 :7_5_1 :7_7_0 :7_8_0 :7_9_0 :7_9_1 :7_13_0 :7_13_1 :7_15_0"/>
    <junction id=":7_17_0" type="internal" x="401.98" y="249.95" incLanes=":7_7_0 7Wi_0 7Wi_1" intLanes=":7_1_0 :7_1_1 :7_3_0 :7_9_0 :7_9_1 :7_11_0 :7_12_0 :7_13_0 :7_13_1"/>
    <junction id=":7_18_0" type="internal" x="399.95" y="248.02" incLanes=":7_11_0 7Ni_0 7Ni_1" intLanes=":7_0_0 :7_1_0 :7_1_1 :7_5_0 :7_5_1 :7_7_0 :7_13_0 :7_13_1 :7_15_0"/>
    <junction id=":7_19_0" type="internal" x="398.02" y="250.05" incLanes=":7_15_0 7Ei_0 7Ei_1" intLanes=":7_1_0 :7_1_1 :7_3_0 :7_4_0 :7_5_0 :7_5_1 :7_9_0 :7_9_1 :7_11_0"/>
    <junction id=":8_16_0" type="internal" x="550.05" y="251.98" incLanes=":8_3_0 8Si_0 8Si_1" intLanes=":8_5_0 :8_5_1 :8_7_0 :8_8_0 :8_9_0 :8_9_1 :8_13_0 :8_13_1 :8_15_0"/>
    <junction id=":8_17_0" type="internal" x="551.98" y="249.95" incLanes=":8_7_0 8Wi_0 8Wi_1" intLanes=":8_1_0 :8_1_1 :8_3_0 :8_9_0 :8_9_1 :8_11_0 :8_12_0 :8_13_0 :8_13_1"/>
    <junction id=":8_18_0" type="internal" x="549.95" y="248.02" incLanes=":8_11_0 8Ni_0 8Ni_1" intLanes=":8_0_0 :8_1_0 :8_1_1 :8_5_0 :8_5_1 :8_7_0 :8_13_0 :8_13_1 :8_15_0"/>
    <junction id=":8_19_0" type="internal" x="548.02" y="250.05" incLanes=":8_15_0 8Ei_0 8Ei_1" intLanes=":8_1_0 :8_1_1 :8_3_0 :8_4_0 :8_5_0 :8_5_1 :8_9_0 :8_9_1 :8_11_0"/>

    <connection from="0Ei" to="0No" fromLane="0" toLane="0" via=":0_4_0" tl="0" linkIndex="4" dir="r" state="o"/>
    <connection from="0Ei" to="0Wo" fromLane="0" toLane="0" via=":0_5_0" tl="0" linkIndex="5" dir="s" state="o"/>
    <connection from="0Ei" to="0Wo" fromLane="1" toLane="1" via=":0_5_1" tl="0" linkIndex="6" dir="s" state="o"/>
    <connection from="0Ei" to="3Ni" fromLane="1" toLane="1" via=":0_7_0" tl="0" linkIndex="7" dir="l" state="o"/>
    <connection from="0Ni" to="0Wo" fromLane="0" toLane="0" via=":0_0_0" tl="0" linkIndex="0" dir="r" state="o"/>
    <connection from="0Ni" to="3Ni" fromLane="0" toLane="0" via=":0_1_0" tl="0" linkIndex="1" dir="s" state="o"/>
    <connection from="0Ni" to="3Ni" fromLane="1" toLane="1" via=":0_1_1" tl="0" linkIndex="2" dir="s" state="o"/>
    <connection from="0Ni" to="1Wi" fromLane="1" toLane="1" via=":0_3_0" tl="0" linkIndex="3" dir="l" state="o"/>
    <connection from="0Si" to="1Wi" fromLane="0" toLane="0" via=":0_8_0" tl="0" linkIndex="8" dir="r" state="o"/>
    <connection from="0Si" to="0No" fromLane="0" toLane="0" via=":0_9_0" tl="0" linkIndex="9" dir="s" state="o"/>
    <connection from="0Si" to="0No" fromLane="1" toLane="1" via=":0_9_1" tl="0" linkIndex="10" dir="s" state="o"/>
    <connection from="0Si" to="0Wo" fromLane="1" toLane="1" via=":0_11_0" tl="0" linkIndex="11" dir="l" state="o"/>
    <connection from="0Wi" to="3Ni" fromLane="0" toLane="0" via=":0_12_0" tl="0" linkIndex="12" dir="r" state="o"/>
    <connection from="0Wi" to="1Wi" fromLane="0" toLane="0" via=":0_13_0" tl="0" linkIndex="13" dir="s" state="o"/>
    <connection from="0Wi" to="1Wi" fromLane="1" toLane="1" via=":0_13_1" tl="0" linkIndex="14" dir="s" state="o"/>
    <connection from="0Wi" to="0No" fromLane="1" toLane="1" via=":0_15_0" tl="0" linkIndex="15" dir="l" state="o"/>
    <connection from="1Ei" to="1No" fromLane="0" toLane="0" via=":1_4_0" tl="1" linkIndex="4" dir="r" state="o"/>
    <connection from="1Ei" to="0Ei" fromLane="0" toLane="0" via=":1_5_0" tl="1" linkIndex="5" dir="s" state="o"/>
    <connection from="1Ei" to="0Ei" fromLane="1" toLane="1" via=":1_5_1" tl="1" linkIndex="6" dir="s" state="o"/>
    <connection from="1Ei" to="4Ni" fromLane="1" toLane="1" via=":1_7_0" tl="1" linkIndex="7" dir="l" state="o"/>
    <connection from="1Ni" to="0Ei" fromLane="0" toLane="0" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="1Ni" to="4Ni" fromLane="0" toLane="0" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="o"/>
    <connection from="1Ni" to="4Ni" fromLane="1" toLane="1" via=":1_1_1" tl="1" linkIndex="2" dir="s" state="o"/>
    <connection from="1Ni" to="2Wi" fromLane="1" toLane="1" via=":1_3_0" tl="1" linkIndex="3" dir="l" state="o"/>
    <connection from="1Si" to="2Wi" fromLane="0" toLane="0" via=":1_8_0" tl="1" linkIndex="8" dir="r" state="o"/>
    <connection from="1Si" to="1No" fromLane="0" toLane="0" via=":1_9_0" tl="1" linkIndex="9" dir="s" state="o"/>
    <connection from="1Si" to="1No" fromLane="1" toLane="1" via=":1_9_1" tl="1" linkIndex="10" dir="s" state="o"/>
    <connection from="1Si" to="0Ei" fromLane="1" toLane="1" via=":1_11_0" tl="1" linkIndex="11" dir="l" state="o"/>
    <connection from="1Wi" to="4Ni" fromLane="0" toLane="0" via=":1_12_0" tl="1" linkIndex="12" dir="r" state="o"/>
    <connection from="1Wi" to="2Wi" fromLane="0" toLane="0" via=":1_13_0" tl="1" linkIndex="13" dir="s" state="o"/>
    <connection from="1Wi" to="2Wi" fromLane="1" toLane="1" via=":1_13_1" tl="1" linkIndex="14" dir="s" state="o"/>
    <connection from="1Wi" to="1No" fromLane="1" toLane="1" via=":1_15_0" tl="1" linkIndex="15" dir="l" state="o"/>
    <connection from="2Ei" to="2No" fromLane="0" toLane="0" via=":2_4_0" tl="2" linkIndex="4" dir="r" state="o"/>
    <connection from="2Ei" to="1Ei" fromLane="0" toLane="0" via=":2_5_0" tl="2" linkIndex="5" dir="s" state="o"/>
    <connection from="2Ei" to="1Ei" fromLane="1" toLane="1" via=":2_5_1" tl="2" linkIndex="6" dir="s" state="o"/>
    <connection from="2Ei" to="5Ni" fromLane="1" toLane="1" via=":2_7_0" tl="2" linkIndex="7" dir="l" state="o"/>
    <connection from="2Ni" to="1Ei" fromLane="0" toLane="0" via=":2_0_0" tl="2" linkIndex="0" dir="r" state="o"/>
    <connection from="2Ni" to="5Ni" fromLane="0" toLane="0" via=":2_1_0" tl="2" linkIndex="1" dir="s" state="o"/>
    <connection from="2Ni" to="5Ni" fromLane="1" toLane="1" via=":2_1_1" tl="2" linkIndex="2" dir="s" state="o"/>
    <connection from="2Ni" to="2Eo" fromLane="1" toLane="1" via=":2_3_0" tl="2" linkIndex="3" dir="l" state="o"/>
    <connection from="2Si" to="2Eo" fromLane="0" toLane="0" via=":2_8_0" tl="2" linkIndex="8" dir="r" state="o"/>
    <connection from="2Si" to="2No" fromLane="0" toLane="0" via=":2_9_0" tl="2" linkIndex="9" dir="s" state="o"/>
    <connection from="2Si" to="2No" fromLane="1" toLane="1" via=":2_9_1" tl="2" linkIndex="10" dir="s" state="o"/>
    <connection from="2Si" to="1Ei" fromLane="1" toLane="1" via=":2_11_0" tl="2" linkIndex="11" dir="l" state="o"/>
    <connection from="2Wi" to="5Ni" fromLane="0" toLane="0" via=":2_12_0" tl="2" linkIndex="12" dir="r" state="o"/>
    <connection from="2Wi" to="2Eo" fromLane="0" toLane="0" via=":2_13_0" tl="2" linkIndex="13" dir="s" state="o"/>
    <connection from="2Wi" to="2Eo" fromLane="1" toLane="1" via=":2_13_1" tl="2" linkIndex="14" dir="s" state="o"/>
    <connection from="2Wi" to="2No" fromLane="1" toLane="1" via=":2_15_0" tl="2" linkIndex="15" dir="l" state="o"/>
    <connection from="3Ei" to="0Si" fromLane="0" toLane="0" via=":3_4_0" tl="3" linkIndex="4" dir="r" state="o"/>
    <connection from="3Ei" to="3Wo" fromLane="0" toLane="0" via=":3_5_0" tl="3" linkIndex="5" dir="s" state="o"/>
    <connection from="3Ei" to="3Wo" fromLane="1" toLane="1" via=":3_5_1" tl="3" linkIndex="6" dir="s" state="o"/>
    <connection from="3Ei" to="6Ni" fromLane="1" toLane="1" via=":3_7_0" tl="3" linkIndex="7" dir="l" state="o"/>
    <connection from="3Ni" to="3Wo" fromLane="0" toLane="0" via=":3_0_0" tl="3" linkIndex="0" dir="r" state="o"/>
    <connection from="3Ni" to="6Ni" fromLane="0" toLane="0" via=":3_1_0" tl="3" linkIndex="1" dir="s" state="o"/>
    <connection from="3Ni" to="6Ni" fromLane="1" toLane="1" via=":3_1_1" tl="3" linkIndex="2" dir="s" state="o"/>
    <connection from="3Ni" to="4Wi" fromLane="1" toLane="1" via=":3_3_0" tl="3" linkIndex="3" dir="l" state="o"/>
    <connection from="3Si" to="4Wi" fromLane="0" toLane="0" via=":3_8_0" tl="3" linkIndex="8" dir="r" state="o"/>
    <connection from="3Si" to="0Si" fromLane="0" toLane="0" via=":3_9_0" tl="3" linkIndex="9" dir="s" state="o"/>
    <connection from="3Si" to="0Si" fromLane="1" toLane="1" via=":3_9_1" tl="3" linkIndex="10" dir="s" state="o"/>
    <connection from="3Si" to="3Wo" fromLane="1" toLane="1" via=":3_11_0" tl="3" linkIndex="11" dir="l" state="o"/>
    <connection from="3Wi" to="6Ni" fromLane="0" toLane="0" via=":3_12_0" tl="3" linkIndex="12" dir="r" state="o"/>
    <connection from="3Wi" to="4Wi" fromLane="0" toLane="0" via=":3_13_0" tl="3" linkIndex="13" dir="s" state="o"/>
    <connection from="3Wi" to="4Wi" fromLane="1" toLane="1" via=":3_13_1" tl="3" linkIndex="14" dir="s" state="o"/>
    <connection from="3Wi" to="0Si" fromLane="1" toLane="1" via=":3_15_0" tl="3" linkIndex="15" dir="l" state="o"/>
    <connection from="4Ei" to="1Si" fromLane="0" toLane="0" via=":4_4_0" tl="4" linkIndex="4" dir="r" state="o"/>
    <connection from="4Ei" to="3Ei" fromLane="0" toLane="0" via=":4_5_0" tl="4" linkIndex="5" dir="s" state="o"/>
    <connection from="4Ei" to="3Ei" fromLane="1" toLane="1" via=":4_5_1" tl="4" linkIndex="6" dir="s" state="o"/>
    <connection from="4Ei" to="7Ni" fromLane="1" toLane="1" via=":4_7_0" tl="4" linkIndex="7" dir="l" state="o"/>
    <connection from="4Ni" to="3Ei" fromLane="0" toLane="0" via=":4_0_0" tl="4" linkIndex="0" dir="r" state="o"/>
    <connection from="4Ni" to="7Ni" fromLane="0" toLane="0" via=":4_1_0" tl="4" linkIndex="1" dir="s" state="o"/>
    <connection from="4Ni" to="7Ni" fromLane="1" toLane="1" via=":4_1_1" tl="4" linkIndex="2" dir="s" state="o"/>
    <connection from="4Ni" to="5Wi" fromLane="1" toLane="1" via=":4_3_0" tl="4" linkIndex="3" dir="l" state="o"/>
    <connection from="4Si" to="5Wi" fromLane="0" toLane="0" via=":4_8_0" tl="4" linkIndex="8" dir="r" state="o"/>
    <connection from="4Si" to="1Si" fromLane="0" toLane="0" via=":4_9_0" tl="4" linkIndex="9" dir="s" state="o"/>
    <connection from="4Si" to="1Si" fromLane="1" toLane="1" via=":4_9_1" tl="4" linkIndex="10" dir="s" state="o"/>
    <connection from="4Si" to="3Ei" fromLane="1" toLane="1" via=":4_11_0" tl="4" linkIndex="11" dir="l" state="o"/>
    <connection from="4Wi" to="7Ni" fromLane="0" toLane="0" via=":4_12_0" tl="4" linkIndex="12" dir="r" state="o"/>
    <connection from="4Wi" to="5Wi" fromLane="0" toLane="0" via=":4_13_0" tl="4" linkIndex="13" dir="s" state="o"/>
    <connection from="4Wi" to="5Wi" fromLane="1" toLane="1" via=":4_13_1" tl="4" linkIndex="14" dir="s" state="o"/>
    <connection from="4Wi" to="1Si" fromLane="1" toLane="1" via=":4_15_0" tl="4" linkIndex="15" dir="l" state="o"/>
    <connection from="5Ei" to="2Si" fromLane="0" toLane="0" via=":5_4_0" tl="5" linkIndex="4" dir="r" state="o"/>
    <connection from="5Ei" to="4Ei" fromLane="0" toLane="0" via=":5_5_0" tl="5" linkIndex="5" dir="s" state="o"/>
    <connection from="5Ei" to="4Ei" fromLane="1" toLane="1" via=":5_5_1" tl="5" linkIndex="6" dir="s" state="o"/>
    <connection from="5Ei" to="8Ni" fromLane="1" toLane="1" via=":5_7_0" tl="5" linkIndex="7" dir="l" state="o"/>
    <connection from="5Ni" to="4Ei" fromLane="0" toLane="0" via=":5_0_0" tl="5" linkIndex="0" dir="r" state="o"/>
    <connection from="5Ni" to="8Ni" fromLane="0" toLane="0" via=":5_1_0" tl="5" linkIndex="1" dir="s" state="o"/>
    <connection from="5Ni" to="8Ni" fromLane="1" toLane="1" via=":5_1_1" tl="5" linkIndex="2" dir="s" state="o"/>
    <connection from="5Ni" to="5Eo" fromLane="1" toLane="1" via=":5_3_0" tl="5" linkIndex="3" dir="l" state="o"/>
    <connection from="5Si" to="5Eo" fromLane="0" toLane="0" via=":5_8_0" tl="5" linkIndex="8" dir="r" state="o"/>
    <connection from="5Si" to="2Si" fromLane="0" toLane="0" via=":5_9_0" tl="5" linkIndex="9" dir="s" state="o"/>
    <connection from="5Si" to="2Si" fromLane="1" toLane="1" via=":5_9_1" tl="5" linkIndex="10" dir="s" state="o"/>
    <connection from="5Si" to="4Ei" fromLane="1" toLane="1" via=":5_11_0" tl="5" linkIndex="11" dir="l" state="o"/>
    <connection from="5Wi" to="8Ni" fromLane="0" toLane="0" via=":5_12_0" tl="5" linkIndex="12" dir="r" state="o"/>
    <connection from="5Wi" to="5Eo" fromLane="0" toLane="0" via=":5_13_0" tl="5" linkIndex="13" dir="s" state="o"/>
    <connection from="5Wi" to="5Eo" fromLane="1" toLane="1" via=":5_13_1" tl="5" linkIndex="14" dir="s" state="o"/>
    <connection from="5Wi" to="2Si" fromLane="1" toLane="1" via=":5_15_0" tl="5" linkIndex="15" dir="l" state="o"/>
    <connection from="6Ei" to="3Si" fromLane="0" toLane="0" via=":6_4_0" tl="6" linkIndex="4" dir="r" state="o"/>
    <connection from="6Ei" to="6Wo" fromLane="0" toLane="0" via=":6_5_0" tl="6" linkIndex="5" dir="s" state="o"/>
    <connection from="6Ei" to="6Wo" fromLane="1" toLane="1" via=":6_5_1" tl="6" linkIndex="6" dir="s" state="o"/>
    <connection from="6Ei" to="6So" fromLane="1" toLane="1" via=":6_7_0" tl="6" linkIndex="7" dir="l" state="o"/>
    <connection from="6Ni" to="6Wo" fromLane="0" toLane="0" via=":6_0_0" tl="6" linkIndex="0" dir="r" state="o"/>
    <connection from="6Ni" to="6So" fromLane="0" toLane="0" via=":6_1_0" tl="6" linkIndex="1" dir="s" state="o"/>
    <connection from="6Ni" to="6So" fromLane="1" toLane="1" via=":6_1_1" tl="6" linkIndex="2" dir="s" state="o"/>
    <connection from="6Ni" to="7Wi" fromLane="1" toLane="1" via=":6_3_0" tl="6" linkIndex="3" dir="l" state="o"/>
    <connection from="6Si" to="7Wi" fromLane="0" toLane="0" via=":6_8_0" tl="6" linkIndex="8" dir="r" state="o"/>
    <connection from="6Si" to="3Si" fromLane="0" toLane="0" via=":6_9_0" tl="6" linkIndex="9" dir="s" state="o"/>
    <connection from="6Si" to="3Si" fromLane="1" toLane="1" via=":6_9_1" tl="6" linkIndex="10" dir="s" state="o"/>
    <connection from="6Si" to="6Wo" fromLane="1" toLane="1" via=":6_11_0" tl="6" linkIndex="11" dir="l" state="o"/>
    <connection from="6Wi" to="6So" fromLane="0" toLane="0" via=":6_12_0" tl="6" linkIndex="12" dir="r" state="o"/>
    <connection from="6Wi" to="7Wi" fromLane="0" toLane="0" via=":6_13_0" tl="6" linkIndex="13" dir="s" state="o"/>
    <connection from="6Wi" to="7Wi" fromLane="1" toLane="1" via=":6_13_1" tl="6" linkIndex="14" dir="s" state="o"/>
    <connection from="6Wi" to="3Si" fromLane="1" toLane="1" via=":6_15_0" tl="6" linkIndex="15" dir="l" state="o"/>
    <connection from="7Ei" to="4Si" fromLane="0" toLane="0" via=":7_4_0" tl="7" linkIndex="4" dir="r" state="o"/>
    <connection from="7Ei" to="6Ei" fromLane="0" toLane="0" via=":7_5_0" tl="7" linkIndex="5" dir="s" state="o"/>
    <connection from="7Ei" to="6Ei" fromLane="1" toLane="1" via=":7_5_1" tl="7" linkIndex="6" dir="s" state="o"/>
    <connection from="7Ei" to="7So" fromLane="1" toLane="1" via=":7_7_0" tl="7" linkIndex="7" dir="l" state="o"/>
    <connection from="7Ni" to="6Ei" fromLane="0" toLane="0" via=":7_0_0" tl="7" linkIndex="0" dir="r" state="o"/>
    <connection from="7Ni" to="7So" fromLane="0" toLane="0" via=":7_1_0" tl="7" linkIndex="1" dir="s" state="o"/>
    <connection from="7Ni" to="7So" fromLane="1" toLane="1" via=":7_1_1" tl="7" linkIndex="2" dir="s" state="o"/>
    <connection from="7Ni" to="8Wi" fromLane="1" toLane="1" via=":7_3_0" tl="7" linkIndex="3" dir="l" state="o"/>
    <connection from="7Si" to="8Wi" fromLane="0" toLane="0" via=":7_8_0" tl="7" linkIndex="8" dir="r" state="o"/>
    <connection from="7Si" to="4Si" fromLane="0" toLane="0" via=":7_9_0" tl="7" linkIndex="9" dir="s" state="o"/>
    <connection from="7Si" to="4Si" fromLane="1" toLane="1" via=":7_9_1" tl="7" linkIndex="10" dir="s" state="o"/>
    <connection from="7Si" to="6Ei" fromLane="1" toLane="1" via=":7_11_0" tl="7" linkIndex="11" dir="l" state="o"/>
    <connection from="7Wi" to="7So" fromLane="0" toLane="0" via=":7_12_0" tl="7" linkIndex="12" dir="r" state="o"/>
    <connection from="7Wi" to="8Wi" fromLane="0" toLane="0" via=":7_13_0" tl="7" linkIndex="13" dir="s" state="o"/>
    <connection from="7Wi" to="8Wi" fromLane="1" toLane="1" via=":7_13_1" tl="7" linkIndex="14" dir="s" state="o"/>
    <connection from="7Wi" to="4Si" fromLane="1" toLane="1" via=":7_15_0" tl="7" linkIndex="15" dir="l" state="o"/>
    <connection from="8Ei" to="5Si" fromLane="0" toLane="0" via=":8_4_0" tl="8" linkIndex="4" dir="r" state="o"/>
    <connection from="8Ei" to="7Ei" fromLane="0" toLane="0" via=":8_5_0" tl="8" linkIndex="5" dir="s" state="o"/>
    <connection from="8Ei" to="7Ei" fromLane="1" toLane="1" via=":8_5_1" tl="8" linkIndex="6" dir="s" state="o"/>
    <connection from="8Ei" to="8So" fromLane="1" toLane="1" via=":8_7_0" tl="8" linkIndex="7" dir="l" state="o"/>
    <connection from="8Ni" to="7Ei" fromLane="0" toLane="0" via=":8_0_0" tl="8" linkIndex="0" dir="r" state="o"/>
    <connection from="8Ni" to="8So" fromLane="0" toLane="0" via=":8_1_0" tl="8" linkIndex="1" dir="s" state="o"/>
    <connection from="8Ni" to="8So" fromLane="1" toLane="1" via=":8_1_1" tl="8" linkIndex="2" dir="s" state="o"/>
    <connection from="8Ni" to="8Eo" fromLane="1" toLane="1" via=":8_3_0" tl="8" linkIndex="3" dir="l" state="o"/>
    <connection from="8Si" to="8Eo" fromLane="0" toLane="0" via=":8_8_0" tl="8" linkIndex="8" dir="r" state="o"/>
    <connection from="8Si" to="5Si" fromLane="0" toLane="0" via=":8_9_0" tl="8" linkIndex="9" dir="s" state="o"/>
    <connection from="8Si" to="5Si" fromLane="1" toLane="1" via=":8_9_1" tl="8" linkIndex="10" dir="s" state="o"/>
    <connection from="8Si" to="7Ei" fromLane="1" toLane="1" via=":8_11_0" tl="8" linkIndex="11" dir="l" state="o"/>
    <connection from="8Wi" to="8So" fromLane="0" toLane="0" via=":8_12_0" tl="8" linkIndex="12" dir="r" state="o"/>
    <connection from="8Wi" to="8Eo" fromLane="0" toLane="0" via=":8_13_0" tl="8" linkIndex="13" dir="s" state="o"/>
    <connection from="8Wi" to="8Eo" fromLane="1" toLane="1" via=":8_13_1" tl="8" linkIndex="14" dir="s" state="o"/>
    <connection from="8Wi" to="5Si" fromLane="1" toLane="1" via=":8_15_0" tl="8" linkIndex="15" dir="l" state="o"/>

    <connection from=":0_0" to="0Wo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_1" to="3Ni" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_1" to="3Ni" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":0_3" to="1Wi" fromLane="0" toLane="1" via=":0_16_0" dir="s" state="m"/>
    <connection from=":0_16" to="1Wi" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":0_4" to="0No" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_5" to="0Wo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_5" to="0Wo" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":0_7" to="3Ni" fromLane="0" toLane="1" via=":0_17_0" dir="s" state="m"/>
    <connection from=":0_17" to="3Ni" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":0_8" to="1Wi" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_9" to="0No" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_9" to="0No" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":0_11" to="0Wo" fromLane="0" toLane="1" via=":0_18_0" dir="s" state="m"/>
    <connection from=":0_18" to="0Wo" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":0_12" to="3Ni" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_13" to="1Wi" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_13" to="1Wi" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":0_15" to="0No" fromLane="0" toLane="1" via=":0_19_0" dir="s" state="m"/>
    <connection from=":0_19" to="0No" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_0" to="0Ei" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_1" to="4Ni" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_1" to="4Ni" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_3" to="2Wi" fromLane="0" toLane="1" via=":1_16_0" dir="s" state="m"/>
    <connection from=":1_16" to="2Wi" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_4" to="1No" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_5" to="0Ei" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_5" to="0Ei" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_7" to="4Ni" fromLane="0" toLane="1" via=":1_17_0" dir="s" state="m"/>
    <connection from=":1_17" to="4Ni" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_8" to="2Wi" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_9" to="1No" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_9" to="1No" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_11" to="0Ei" fromLane="0" toLane="1" via=":1_18_0" dir="s" state="m"/>
    <connection from=":1_18" to="0Ei" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_12" to="4Ni" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_13" to="2Wi" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_13" to="2Wi" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_15" to="1No" fromLane="0" toLane="1" via=":1_19_0" dir="s" state="m"/>
    <connection from=":1_19" to="1No" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_0" to="1Ei" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_1" to="5Ni" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_1" to="5Ni" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_3" to="2Eo" fromLane="0" toLane="1" via=":2_16_0" dir="s" state="m"/>
    <connection from=":2_16" to="2Eo" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_4" to="2No" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_5" to="1Ei" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_5" to="1Ei" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_7" to="5Ni" fromLane="0" toLane="1" via=":2_17_0" dir="s" state="m"/>
    <connection from=":2_17" to="5Ni" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_8" to="2Eo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_9" to="2No" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_9" to="2No" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_11" to="1Ei" fromLane="0" toLane="1" via=":2_18_0" dir="s" state="m"/>
    <connection from=":2_18" to="1Ei" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_12" to="5Ni" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_13" to="2Eo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_13" to="2Eo" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_15" to="2No" fromLane="0" toLane="1" via=":2_19_0" dir="s" state="m"/>
    <connection from=":2_19" to="2No" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":3_0" to="3Wo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_1" to="6Ni" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_1" to="6Ni" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3_3" to="4Wi" fromLane="0" toLane="1" via=":3_16_0" dir="s" state="m"/>
    <connection from=":3_16" to="4Wi" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":3_4" to="0Si" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_5" to="3Wo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_5" to="3Wo" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3_7" to="6Ni" fromLane="0" toLane="1" via=":3_17_0" dir="s" state="m"/>
    <connection from=":3_17" to="6Ni" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":3_8" to="4Wi" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_9" to="0Si" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_9" to="0Si" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3_11" to="3Wo" fromLane="0" toLane="1" via=":3_18_0" dir="s" state="m"/>
    <connection from=":3_18" to="3Wo" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":3_12" to="6Ni" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_13" to="4Wi" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_13" to="4Wi" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3_15" to="0Si" fromLane="0" toLane="1" via=":3_19_0" dir="s" state="m"/>
    <connection from=":3_19" to="0Si" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_0" to="3Ei" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_1" to="7Ni" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_1" to="7Ni" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4_3" to="5Wi" fromLane="0" toLane="1" via=":4_16_0" dir="s" state="m"/>
    <connection from=":4_16" to="5Wi" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_4" to="1Si" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_5" to="3Ei" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_5" to="3Ei" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4_7" to="7Ni" fromLane="0" toLane="1" via=":4_17_0" dir="s" state="m"/>
    <connection from=":4_17" to="7Ni" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_8" to="5Wi" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_9" to="1Si" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_9" to="1Si" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4_11" to="3Ei" fromLane="0" toLane="1" via=":4_18_0" dir="s" state="m"/>
    <connection from=":4_18" to="3Ei" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_12" to="7Ni" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_13" to="5Wi" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_13" to="5Wi" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4_15" to="1Si" fromLane="0" toLane="1" via=":4_19_0" dir="s" state="m"/>
    <connection from=":4_19" to="1Si" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":5_0" to="4Ei" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_1" to="8Ni" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_1" to="8Ni" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":5_3" to="5Eo" fromLane="0" toLane="1" via=":5_16_0" dir="s" state="m"/>
    <connection from=":5_16" to="5Eo" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":5_4" to="2Si" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_5" to="4Ei" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_5" to="4Ei" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":5_7" to="8Ni" fromLane="0" toLane="1" via=":5_17_0" dir="s" state="m"/>
    <connection from=":5_17" to="8Ni" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":5_8" to="5Eo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_9" to="2Si" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_9" to="2Si" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":5_11" to="4Ei" fromLane="0" toLane="1" via=":5_18_0" dir="s" state="m"/>
    <connection from=":5_18" to="4Ei" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":5_12" to="8Ni" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_13" to="5Eo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_13" to="5Eo" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":5_15" to="2Si" fromLane="0" toLane="1" via=":5_19_0" dir="s" state="m"/>
    <connection from=":5_19" to="2Si" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_0" to="6Wo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_1" to="6So" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_1" to="6So" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_3" to="7Wi" fromLane="0" toLane="1" via=":6_16_0" dir="s" state="m"/>
    <connection from=":6_16" to="7Wi" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_4" to="3Si" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_5" to="6Wo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_5" to="6Wo" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_7" to="6So" fromLane="0" toLane="1" via=":6_17_0" dir="s" state="m"/>
    <connection from=":6_17" to="6So" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_8" to="7Wi" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_9" to="3Si" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_9" to="3Si" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_11" to="6Wo" fromLane="0" toLane="1" via=":6_18_0" dir="s" state="m"/>
    <connection from=":6_18" to="6Wo" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_12" to="6So" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_13" to="7Wi" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_13" to="7Wi" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_15" to="3Si" fromLane="0" toLane="1" via=":6_19_0" dir="s" state="m"/>
    <connection from=":6_19" to="3Si" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":7_0" to="6Ei" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_1" to="7So" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_1" to="7So" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":7_3" to="8Wi" fromLane="0" toLane="1" via=":7_16_0" dir="s" state="m"/>
    <connection from=":7_16" to="8Wi" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":7_4" to="4Si" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_5" to="6Ei" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_5" to="6Ei" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":7_7" to="7So" fromLane="0" toLane="1" via=":7_17_0" dir="s" state="m"/>
    <connection from=":7_17" to="7So" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":7_8" to="8Wi" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_9" to="4Si" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_9" to="4Si" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":7_11" to="6Ei" fromLane="0" toLane="1" via=":7_18_0" dir="s" state="m"/>
    <connection from=":7_18" to="6Ei" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":7_12" to="7So" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_13" to="8Wi" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_13" to="8Wi" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":7_15" to="4Si" fromLane="0" toLane="1" via=":7_19_0" dir="s" state="m"/>
    <connection from=":7_19" to="4Si" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":8_0" to="7Ei" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_1" to="8So" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_1" to="8So" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8_3" to="8Eo" fromLane="0" toLane="1" via=":8_16_0" dir="s" state="m"/>
    <connection from=":8_16" to="8Eo" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":8_4" to="5Si" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_5" to="7Ei" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_5" to="7Ei" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8_7" to="8So" fromLane="0" toLane="1" via=":8_17_0" dir="s" state="m"/>
    <connection from=":8_17" to="8So" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":8_8" to="8Eo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_9" to="5Si" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_9" to="5Si" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8_11" to="7Ei" fromLane="0" toLane="1" via=":8_18_0" dir="s" state="m"/>
    <connection from=":8_18" to="7Ei" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":8_12" to="8So" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_13" to="8Eo" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_13" to="8Eo" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8_15" to="5Si" fromLane="0" toLane="1" via=":8_19_0" dir="s" state="m"/>
    <connection from=":8_19" to="5Si" fromLane="0" toLane="1" dir="s" state="M"/>

</net>
