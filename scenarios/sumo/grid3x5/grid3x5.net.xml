<?xml version="1.0" encoding="UTF-8"?>


<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1200.00,800.00" origBoundary="0.00,0.00,1200.00,800.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" shape="193.60,212.00 193.25,209.55 192.20,207.80 190.45,206.75 188.00,206.40"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="24.00" shape="193.60,212.00 193.60,188.00"/>
        <lane id=":A0_1_1" index="1" speed="13.89" length="24.00" shape="196.80,212.00 196.80,188.00"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="9.84" length="6.30" shape="200.00,212.00 200.71,205.74"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" speed="9.84" length="15.70" shape="200.71,205.74 200.75,205.35 203.00,200.60 206.75,197.75 212.00,196.80"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="6.51" length="9.03" shape="212.00,206.40 209.55,206.75 207.80,207.80 206.75,209.55 206.40,212.00"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="13.89" length="24.00" shape="212.00,206.40 188.00,206.40"/>
        <lane id=":A0_5_1" index="1" speed="13.89" length="24.00" shape="212.00,203.20 188.00,203.20"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="9.84" length="6.30" shape="212.00,200.00 205.74,199.29"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" speed="9.84" length="15.70" shape="205.74,199.29 205.35,199.25 200.60,197.00 197.75,193.25 196.80,188.00"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="6.51" length="9.03" shape="206.40,188.00 206.75,190.45 207.80,192.20 209.55,193.25 212.00,193.60"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="13.89" length="24.00" shape="206.40,188.00 206.40,212.00"/>
        <lane id=":A0_9_1" index="1" speed="13.89" length="24.00" shape="203.20,188.00 203.20,212.00"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="9.84" length="6.30" shape="200.00,188.00 199.29,194.26"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" speed="9.84" length="15.70" shape="199.29,194.26 199.25,194.65 197.00,199.40 193.25,202.25 188.00,203.20"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="6.51" length="9.03" shape="188.00,193.60 190.45,193.25 192.20,192.20 193.25,190.45 193.60,188.00"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="13.89" length="24.00" shape="188.00,193.60 212.00,193.60"/>
        <lane id=":A0_13_1" index="1" speed="13.89" length="24.00" shape="188.00,196.80 212.00,196.80"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="9.84" length="6.30" shape="188.00,200.00 194.26,200.71"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" speed="9.84" length="15.70" shape="194.26,200.71 194.65,200.75 199.40,203.00 202.25,206.75 203.20,212.00"/>
    </edge>
    <edge id=":A0A1.120.00_0" function="internal">
        <lane id=":A0A1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="206.40,316.00 206.40,324.00"/>
        <lane id=":A0A1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="203.20,316.00 203.20,324.00"/>
        <lane id=":A0A1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="203.20,316.00 202.70,318.46 201.60,320.00 200.50,321.54 200.00,324.00"/>
    </edge>
    <edge id=":A0B0.120.00_0" function="internal">
        <lane id=":A0B0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="316.00,193.60 324.00,193.60"/>
        <lane id=":A0B0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="316.00,196.80 324.00,196.80"/>
        <lane id=":A0B0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="316.00,196.80 318.46,197.30 320.00,198.40 321.54,199.50 324.00,200.00"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="193.60,412.00 193.25,409.55 192.20,407.80 190.45,406.75 188.00,406.40"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="24.00" shape="193.60,412.00 193.60,388.00"/>
        <lane id=":A1_1_1" index="1" speed="13.89" length="24.00" shape="196.80,412.00 196.80,388.00"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="9.84" length="6.30" shape="200.00,412.00 200.71,405.74"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="9.84" length="15.70" shape="200.71,405.74 200.75,405.35 203.00,400.60 206.75,397.75 212.00,396.80"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="212.00,406.40 209.55,406.75 207.80,407.80 206.75,409.55 206.40,412.00"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="24.00" shape="212.00,406.40 188.00,406.40"/>
        <lane id=":A1_5_1" index="1" speed="13.89" length="24.00" shape="212.00,403.20 188.00,403.20"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="9.84" length="6.30" shape="212.00,400.00 205.74,399.29"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="9.84" length="15.70" shape="205.74,399.29 205.35,399.25 200.60,397.00 197.75,393.25 196.80,388.00"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" shape="206.40,388.00 206.75,390.45 207.80,392.20 209.55,393.25 212.00,393.60"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="24.00" shape="206.40,388.00 206.40,412.00"/>
        <lane id=":A1_9_1" index="1" speed="13.89" length="24.00" shape="203.20,388.00 203.20,412.00"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="9.84" length="6.30" shape="200.00,388.00 199.29,394.26"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="9.84" length="15.70" shape="199.29,394.26 199.25,394.65 197.00,399.40 193.25,402.25 188.00,403.20"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" shape="188.00,393.60 190.45,393.25 192.20,392.20 193.25,390.45 193.60,388.00"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="24.00" shape="188.00,393.60 212.00,393.60"/>
        <lane id=":A1_13_1" index="1" speed="13.89" length="24.00" shape="188.00,396.80 212.00,396.80"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="9.84" length="6.30" shape="188.00,400.00 194.26,400.71"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="9.84" length="15.70" shape="194.26,400.71 194.65,400.75 199.40,403.00 202.25,406.75 203.20,412.00"/>
    </edge>
    <edge id=":A1A0.120.00_0" function="internal">
        <lane id=":A1A0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="193.60,284.00 193.60,276.00"/>
        <lane id=":A1A0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="196.80,284.00 196.80,276.00"/>
        <lane id=":A1A0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="196.80,284.00 197.30,281.54 198.40,280.00 199.50,278.46 200.00,276.00"/>
    </edge>
    <edge id=":A1A2.120.00_0" function="internal">
        <lane id=":A1A2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="206.40,516.00 206.40,524.00"/>
        <lane id=":A1A2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="203.20,516.00 203.20,524.00"/>
        <lane id=":A1A2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="203.20,516.00 202.70,518.46 201.60,520.00 200.50,521.54 200.00,524.00"/>
    </edge>
    <edge id=":A1B1.120.00_0" function="internal">
        <lane id=":A1B1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="316.00,393.60 324.00,393.60"/>
        <lane id=":A1B1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="316.00,396.80 324.00,396.80"/>
        <lane id=":A1B1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="316.00,396.80 318.46,397.30 320.00,398.40 321.54,399.50 324.00,400.00"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" shape="193.60,612.00 193.25,609.55 192.20,607.80 190.45,606.75 188.00,606.40"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="24.00" shape="193.60,612.00 193.60,588.00"/>
        <lane id=":A2_1_1" index="1" speed="13.89" length="24.00" shape="196.80,612.00 196.80,588.00"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="9.84" length="6.30" shape="200.00,612.00 200.71,605.74"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" speed="9.84" length="15.70" shape="200.71,605.74 200.75,605.35 203.00,600.60 206.75,597.75 212.00,596.80"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="6.51" length="9.03" shape="212.00,606.40 209.55,606.75 207.80,607.80 206.75,609.55 206.40,612.00"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="13.89" length="24.00" shape="212.00,606.40 188.00,606.40"/>
        <lane id=":A2_5_1" index="1" speed="13.89" length="24.00" shape="212.00,603.20 188.00,603.20"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="9.84" length="6.30" shape="212.00,600.00 205.74,599.29"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" speed="9.84" length="15.70" shape="205.74,599.29 205.35,599.25 200.60,597.00 197.75,593.25 196.80,588.00"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="6.51" length="9.03" shape="206.40,588.00 206.75,590.45 207.80,592.20 209.55,593.25 212.00,593.60"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="13.89" length="24.00" shape="206.40,588.00 206.40,612.00"/>
        <lane id=":A2_9_1" index="1" speed="13.89" length="24.00" shape="203.20,588.00 203.20,612.00"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="9.84" length="6.30" shape="200.00,588.00 199.29,594.26"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" speed="9.84" length="15.70" shape="199.29,594.26 199.25,594.65 197.00,599.40 193.25,602.25 188.00,603.20"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="6.51" length="9.03" shape="188.00,593.60 190.45,593.25 192.20,592.20 193.25,590.45 193.60,588.00"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="13.89" length="24.00" shape="188.00,593.60 212.00,593.60"/>
        <lane id=":A2_13_1" index="1" speed="13.89" length="24.00" shape="188.00,596.80 212.00,596.80"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="9.84" length="6.30" shape="188.00,600.00 194.26,600.71"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" speed="9.84" length="15.70" shape="194.26,600.71 194.65,600.75 199.40,603.00 202.25,606.75 203.20,612.00"/>
    </edge>
    <edge id=":A2A1.120.00_0" function="internal">
        <lane id=":A2A1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="193.60,484.00 193.60,476.00"/>
        <lane id=":A2A1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="196.80,484.00 196.80,476.00"/>
        <lane id=":A2A1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="196.80,484.00 197.30,481.54 198.40,480.00 199.50,478.46 200.00,476.00"/>
    </edge>
    <edge id=":A2B2.120.00_0" function="internal">
        <lane id=":A2B2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="316.00,593.60 324.00,593.60"/>
        <lane id=":A2B2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="316.00,596.80 324.00,596.80"/>
        <lane id=":A2B2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="316.00,596.80 318.46,597.30 320.00,598.40 321.54,599.50 324.00,600.00"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="393.60,212.00 393.25,209.55 392.20,207.80 390.45,206.75 388.00,206.40"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="24.00" shape="393.60,212.00 393.60,188.00"/>
        <lane id=":B0_1_1" index="1" speed="13.89" length="24.00" shape="396.80,212.00 396.80,188.00"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="9.84" length="6.30" shape="400.00,212.00 400.71,205.74"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" speed="9.84" length="15.70" shape="400.71,205.74 400.75,205.35 403.00,200.60 406.75,197.75 412.00,196.80"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="6.51" length="9.03" shape="412.00,206.40 409.55,206.75 407.80,207.80 406.75,209.55 406.40,212.00"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="13.89" length="24.00" shape="412.00,206.40 388.00,206.40"/>
        <lane id=":B0_5_1" index="1" speed="13.89" length="24.00" shape="412.00,203.20 388.00,203.20"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="9.84" length="6.30" shape="412.00,200.00 405.74,199.29"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" speed="9.84" length="15.70" shape="405.74,199.29 405.35,199.25 400.60,197.00 397.75,193.25 396.80,188.00"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="6.51" length="9.03" shape="406.40,188.00 406.75,190.45 407.80,192.20 409.55,193.25 412.00,193.60"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="13.89" length="24.00" shape="406.40,188.00 406.40,212.00"/>
        <lane id=":B0_9_1" index="1" speed="13.89" length="24.00" shape="403.20,188.00 403.20,212.00"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="9.84" length="6.30" shape="400.00,188.00 399.29,194.26"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" speed="9.84" length="15.70" shape="399.29,194.26 399.25,194.65 397.00,199.40 393.25,202.25 388.00,203.20"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="6.51" length="9.03" shape="388.00,193.60 390.45,193.25 392.20,192.20 393.25,190.45 393.60,188.00"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="13.89" length="24.00" shape="388.00,193.60 412.00,193.60"/>
        <lane id=":B0_13_1" index="1" speed="13.89" length="24.00" shape="388.00,196.80 412.00,196.80"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="9.84" length="6.30" shape="388.00,200.00 394.26,200.71"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" speed="9.84" length="15.70" shape="394.26,200.71 394.65,200.75 399.40,203.00 402.25,206.75 403.20,212.00"/>
    </edge>
    <edge id=":B0A0.120.00_0" function="internal">
        <lane id=":B0A0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="284.00,206.40 276.00,206.40"/>
        <lane id=":B0A0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="284.00,203.20 276.00,203.20"/>
        <lane id=":B0A0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="284.00,203.20 281.54,202.70 280.00,201.60 278.46,200.50 276.00,200.00"/>
    </edge>
    <edge id=":B0B1.120.00_0" function="internal">
        <lane id=":B0B1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="406.40,316.00 406.40,324.00"/>
        <lane id=":B0B1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="403.20,316.00 403.20,324.00"/>
        <lane id=":B0B1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="403.20,316.00 402.70,318.46 401.60,320.00 400.50,321.54 400.00,324.00"/>
    </edge>
    <edge id=":B0C0.120.00_0" function="internal">
        <lane id=":B0C0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="516.00,193.60 524.00,193.60"/>
        <lane id=":B0C0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="516.00,196.80 524.00,196.80"/>
        <lane id=":B0C0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="516.00,196.80 518.46,197.30 520.00,198.40 521.54,199.50 524.00,200.00"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="393.60,412.00 393.25,409.55 392.20,407.80 390.45,406.75 388.00,406.40"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="24.00" shape="393.60,412.00 393.60,388.00"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="24.00" shape="396.80,412.00 396.80,388.00"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.84" length="6.30" shape="400.00,412.00 400.71,405.74"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.84" length="15.70" shape="400.71,405.74 400.75,405.35 403.00,400.60 406.75,397.75 412.00,396.80"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" shape="412.00,406.40 409.55,406.75 407.80,407.80 406.75,409.55 406.40,412.00"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="24.00" shape="412.00,406.40 388.00,406.40"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="24.00" shape="412.00,403.20 388.00,403.20"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.84" length="6.30" shape="412.00,400.00 405.74,399.29"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.84" length="15.70" shape="405.74,399.29 405.35,399.25 400.60,397.00 397.75,393.25 396.80,388.00"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.51" length="9.03" shape="406.40,388.00 406.75,390.45 407.80,392.20 409.55,393.25 412.00,393.60"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="24.00" shape="406.40,388.00 406.40,412.00"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="24.00" shape="403.20,388.00 403.20,412.00"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.84" length="6.30" shape="400.00,388.00 399.29,394.26"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.84" length="15.70" shape="399.29,394.26 399.25,394.65 397.00,399.40 393.25,402.25 388.00,403.20"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" shape="388.00,393.60 390.45,393.25 392.20,392.20 393.25,390.45 393.60,388.00"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="24.00" shape="388.00,393.60 412.00,393.60"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="24.00" shape="388.00,396.80 412.00,396.80"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.84" length="6.30" shape="388.00,400.00 394.26,400.71"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="9.84" length="15.70" shape="394.26,400.71 394.65,400.75 399.40,403.00 402.25,406.75 403.20,412.00"/>
    </edge>
    <edge id=":B1A1.120.00_0" function="internal">
        <lane id=":B1A1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="284.00,406.40 276.00,406.40"/>
        <lane id=":B1A1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="284.00,403.20 276.00,403.20"/>
        <lane id=":B1A1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="284.00,403.20 281.54,402.70 280.00,401.60 278.46,400.50 276.00,400.00"/>
    </edge>
    <edge id=":B1B0.120.00_0" function="internal">
        <lane id=":B1B0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="393.60,284.00 393.60,276.00"/>
        <lane id=":B1B0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="396.80,284.00 396.80,276.00"/>
        <lane id=":B1B0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="396.80,284.00 397.30,281.54 398.40,280.00 399.50,278.46 400.00,276.00"/>
    </edge>
    <edge id=":B1B2.120.00_0" function="internal">
        <lane id=":B1B2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="406.40,516.00 406.40,524.00"/>
        <lane id=":B1B2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="403.20,516.00 403.20,524.00"/>
        <lane id=":B1B2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="403.20,516.00 402.70,518.46 401.60,520.00 400.50,521.54 400.00,524.00"/>
    </edge>
    <edge id=":B1C1.120.00_0" function="internal">
        <lane id=":B1C1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="516.00,393.60 524.00,393.60"/>
        <lane id=":B1C1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="516.00,396.80 524.00,396.80"/>
        <lane id=":B1C1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="516.00,396.80 518.46,397.30 520.00,398.40 521.54,399.50 524.00,400.00"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="393.60,612.00 393.25,609.55 392.20,607.80 390.45,606.75 388.00,606.40"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="24.00" shape="393.60,612.00 393.60,588.00"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="24.00" shape="396.80,612.00 396.80,588.00"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.84" length="6.30" shape="400.00,612.00 400.71,605.74"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="9.84" length="15.70" shape="400.71,605.74 400.75,605.35 403.00,600.60 406.75,597.75 412.00,596.80"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.51" length="9.03" shape="412.00,606.40 409.55,606.75 407.80,607.80 406.75,609.55 406.40,612.00"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="24.00" shape="412.00,606.40 388.00,606.40"/>
        <lane id=":B2_5_1" index="1" speed="13.89" length="24.00" shape="412.00,603.20 388.00,603.20"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="9.84" length="6.30" shape="412.00,600.00 405.74,599.29"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="9.84" length="15.70" shape="405.74,599.29 405.35,599.25 400.60,597.00 397.75,593.25 396.80,588.00"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.51" length="9.03" shape="406.40,588.00 406.75,590.45 407.80,592.20 409.55,593.25 412.00,593.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="24.00" shape="406.40,588.00 406.40,612.00"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="24.00" shape="403.20,588.00 403.20,612.00"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="9.84" length="6.30" shape="400.00,588.00 399.29,594.26"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="9.84" length="15.70" shape="399.29,594.26 399.25,594.65 397.00,599.40 393.25,602.25 388.00,603.20"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.51" length="9.03" shape="388.00,593.60 390.45,593.25 392.20,592.20 393.25,590.45 393.60,588.00"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="24.00" shape="388.00,593.60 412.00,593.60"/>
        <lane id=":B2_13_1" index="1" speed="13.89" length="24.00" shape="388.00,596.80 412.00,596.80"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="9.84" length="6.30" shape="388.00,600.00 394.26,600.71"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="9.84" length="15.70" shape="394.26,600.71 394.65,600.75 399.40,603.00 402.25,606.75 403.20,612.00"/>
    </edge>
    <edge id=":B2A2.120.00_0" function="internal">
        <lane id=":B2A2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="284.00,606.40 276.00,606.40"/>
        <lane id=":B2A2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="284.00,603.20 276.00,603.20"/>
        <lane id=":B2A2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="284.00,603.20 281.54,602.70 280.00,601.60 278.46,600.50 276.00,600.00"/>
    </edge>
    <edge id=":B2B1.120.00_0" function="internal">
        <lane id=":B2B1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="393.60,484.00 393.60,476.00"/>
        <lane id=":B2B1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="396.80,484.00 396.80,476.00"/>
        <lane id=":B2B1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="396.80,484.00 397.30,481.54 398.40,480.00 399.50,478.46 400.00,476.00"/>
    </edge>
    <edge id=":B2C2.120.00_0" function="internal">
        <lane id=":B2C2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="516.00,593.60 524.00,593.60"/>
        <lane id=":B2C2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="516.00,596.80 524.00,596.80"/>
        <lane id=":B2C2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="516.00,596.80 518.46,597.30 520.00,598.40 521.54,599.50 524.00,600.00"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="593.60,212.00 593.25,209.55 592.20,207.80 590.45,206.75 588.00,206.40"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="24.00" shape="593.60,212.00 593.60,188.00"/>
        <lane id=":C0_1_1" index="1" speed="13.89" length="24.00" shape="596.80,212.00 596.80,188.00"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="9.84" length="6.30" shape="600.00,212.00 600.71,205.74"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" speed="9.84" length="15.70" shape="600.71,205.74 600.75,205.35 603.00,200.60 606.75,197.75 612.00,196.80"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="6.51" length="9.03" shape="612.00,206.40 609.55,206.75 607.80,207.80 606.75,209.55 606.40,212.00"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="13.89" length="24.00" shape="612.00,206.40 588.00,206.40"/>
        <lane id=":C0_5_1" index="1" speed="13.89" length="24.00" shape="612.00,203.20 588.00,203.20"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="9.84" length="6.30" shape="612.00,200.00 605.74,199.29"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" speed="9.84" length="15.70" shape="605.74,199.29 605.35,199.25 600.60,197.00 597.75,193.25 596.80,188.00"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="6.51" length="9.03" shape="606.40,188.00 606.75,190.45 607.80,192.20 609.55,193.25 612.00,193.60"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="13.89" length="24.00" shape="606.40,188.00 606.40,212.00"/>
        <lane id=":C0_9_1" index="1" speed="13.89" length="24.00" shape="603.20,188.00 603.20,212.00"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="9.84" length="6.30" shape="600.00,188.00 599.29,194.26"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" speed="9.84" length="15.70" shape="599.29,194.26 599.25,194.65 597.00,199.40 593.25,202.25 588.00,203.20"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="6.51" length="9.03" shape="588.00,193.60 590.45,193.25 592.20,192.20 593.25,190.45 593.60,188.00"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="13.89" length="24.00" shape="588.00,193.60 612.00,193.60"/>
        <lane id=":C0_13_1" index="1" speed="13.89" length="24.00" shape="588.00,196.80 612.00,196.80"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="9.84" length="6.30" shape="588.00,200.00 594.26,200.71"/>
    </edge>
    <edge id=":C0_19" function="internal">
        <lane id=":C0_19_0" index="0" speed="9.84" length="15.70" shape="594.26,200.71 594.65,200.75 599.40,203.00 602.25,206.75 603.20,212.00"/>
    </edge>
    <edge id=":C0B0.120.00_0" function="internal">
        <lane id=":C0B0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="484.00,206.40 476.00,206.40"/>
        <lane id=":C0B0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="484.00,203.20 476.00,203.20"/>
        <lane id=":C0B0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="484.00,203.20 481.54,202.70 480.00,201.60 478.46,200.50 476.00,200.00"/>
    </edge>
    <edge id=":C0C1.120.00_0" function="internal">
        <lane id=":C0C1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="606.40,316.00 606.40,324.00"/>
        <lane id=":C0C1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="603.20,316.00 603.20,324.00"/>
        <lane id=":C0C1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="603.20,316.00 602.70,318.46 601.60,320.00 600.50,321.54 600.00,324.00"/>
    </edge>
    <edge id=":C0D0.120.00_0" function="internal">
        <lane id=":C0D0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="716.00,193.60 724.00,193.60"/>
        <lane id=":C0D0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="716.00,196.80 724.00,196.80"/>
        <lane id=":C0D0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="716.00,196.80 718.46,197.30 720.00,198.40 721.54,199.50 724.00,200.00"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="593.60,412.00 593.25,409.55 592.20,407.80 590.45,406.75 588.00,406.40"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="24.00" shape="593.60,412.00 593.60,388.00"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="24.00" shape="596.80,412.00 596.80,388.00"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.84" length="6.30" shape="600.00,412.00 600.71,405.74"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="9.84" length="15.70" shape="600.71,405.74 600.75,405.35 603.00,400.60 606.75,397.75 612.00,396.80"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.51" length="9.03" shape="612.00,406.40 609.55,406.75 607.80,407.80 606.75,409.55 606.40,412.00"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="24.00" shape="612.00,406.40 588.00,406.40"/>
        <lane id=":C1_5_1" index="1" speed="13.89" length="24.00" shape="612.00,403.20 588.00,403.20"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.84" length="6.30" shape="612.00,400.00 605.74,399.29"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="9.84" length="15.70" shape="605.74,399.29 605.35,399.25 600.60,397.00 597.75,393.25 596.80,388.00"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="6.51" length="9.03" shape="606.40,388.00 606.75,390.45 607.80,392.20 609.55,393.25 612.00,393.60"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="24.00" shape="606.40,388.00 606.40,412.00"/>
        <lane id=":C1_9_1" index="1" speed="13.89" length="24.00" shape="603.20,388.00 603.20,412.00"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="9.84" length="6.30" shape="600.00,388.00 599.29,394.26"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="9.84" length="15.70" shape="599.29,394.26 599.25,394.65 597.00,399.40 593.25,402.25 588.00,403.20"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="6.51" length="9.03" shape="588.00,393.60 590.45,393.25 592.20,392.20 593.25,390.45 593.60,388.00"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="24.00" shape="588.00,393.60 612.00,393.60"/>
        <lane id=":C1_13_1" index="1" speed="13.89" length="24.00" shape="588.00,396.80 612.00,396.80"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="9.84" length="6.30" shape="588.00,400.00 594.26,400.71"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="9.84" length="15.70" shape="594.26,400.71 594.65,400.75 599.40,403.00 602.25,406.75 603.20,412.00"/>
    </edge>
    <edge id=":C1B1.120.00_0" function="internal">
        <lane id=":C1B1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="484.00,406.40 476.00,406.40"/>
        <lane id=":C1B1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="484.00,403.20 476.00,403.20"/>
        <lane id=":C1B1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="484.00,403.20 481.54,402.70 480.00,401.60 478.46,400.50 476.00,400.00"/>
    </edge>
    <edge id=":C1C0.120.00_0" function="internal">
        <lane id=":C1C0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="593.60,284.00 593.60,276.00"/>
        <lane id=":C1C0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="596.80,284.00 596.80,276.00"/>
        <lane id=":C1C0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="596.80,284.00 597.30,281.54 598.40,280.00 599.50,278.46 600.00,276.00"/>
    </edge>
    <edge id=":C1C2.120.00_0" function="internal">
        <lane id=":C1C2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="606.40,516.00 606.40,524.00"/>
        <lane id=":C1C2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="603.20,516.00 603.20,524.00"/>
        <lane id=":C1C2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="603.20,516.00 602.70,518.46 601.60,520.00 600.50,521.54 600.00,524.00"/>
    </edge>
    <edge id=":C1D1.120.00_0" function="internal">
        <lane id=":C1D1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="716.00,393.60 724.00,393.60"/>
        <lane id=":C1D1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="716.00,396.80 724.00,396.80"/>
        <lane id=":C1D1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="716.00,396.80 718.46,397.30 720.00,398.40 721.54,399.50 724.00,400.00"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="593.60,612.00 593.25,609.55 592.20,607.80 590.45,606.75 588.00,606.40"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="24.00" shape="593.60,612.00 593.60,588.00"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="24.00" shape="596.80,612.00 596.80,588.00"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.84" length="6.30" shape="600.00,612.00 600.71,605.74"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="9.84" length="15.70" shape="600.71,605.74 600.75,605.35 603.00,600.60 606.75,597.75 612.00,596.80"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.51" length="9.03" shape="612.00,606.40 609.55,606.75 607.80,607.80 606.75,609.55 606.40,612.00"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="24.00" shape="612.00,606.40 588.00,606.40"/>
        <lane id=":C2_5_1" index="1" speed="13.89" length="24.00" shape="612.00,603.20 588.00,603.20"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="9.84" length="6.30" shape="612.00,600.00 605.74,599.29"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="9.84" length="15.70" shape="605.74,599.29 605.35,599.25 600.60,597.00 597.75,593.25 596.80,588.00"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="6.51" length="9.03" shape="606.40,588.00 606.75,590.45 607.80,592.20 609.55,593.25 612.00,593.60"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="24.00" shape="606.40,588.00 606.40,612.00"/>
        <lane id=":C2_9_1" index="1" speed="13.89" length="24.00" shape="603.20,588.00 603.20,612.00"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="9.84" length="6.30" shape="600.00,588.00 599.29,594.26"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="9.84" length="15.70" shape="599.29,594.26 599.25,594.65 597.00,599.40 593.25,602.25 588.00,603.20"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="6.51" length="9.03" shape="588.00,593.60 590.45,593.25 592.20,592.20 593.25,590.45 593.60,588.00"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="24.00" shape="588.00,593.60 612.00,593.60"/>
        <lane id=":C2_13_1" index="1" speed="13.89" length="24.00" shape="588.00,596.80 612.00,596.80"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="9.84" length="6.30" shape="588.00,600.00 594.26,600.71"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="9.84" length="15.70" shape="594.26,600.71 594.65,600.75 599.40,603.00 602.25,606.75 603.20,612.00"/>
    </edge>
    <edge id=":C2B2.120.00_0" function="internal">
        <lane id=":C2B2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="484.00,606.40 476.00,606.40"/>
        <lane id=":C2B2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="484.00,603.20 476.00,603.20"/>
        <lane id=":C2B2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="484.00,603.20 481.54,602.70 480.00,601.60 478.46,600.50 476.00,600.00"/>
    </edge>
    <edge id=":C2C1.120.00_0" function="internal">
        <lane id=":C2C1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="593.60,484.00 593.60,476.00"/>
        <lane id=":C2C1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="596.80,484.00 596.80,476.00"/>
        <lane id=":C2C1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="596.80,484.00 597.30,481.54 598.40,480.00 599.50,478.46 600.00,476.00"/>
    </edge>
    <edge id=":C2D2.120.00_0" function="internal">
        <lane id=":C2D2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="716.00,593.60 724.00,593.60"/>
        <lane id=":C2D2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="716.00,596.80 724.00,596.80"/>
        <lane id=":C2D2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="716.00,596.80 718.46,597.30 720.00,598.40 721.54,599.50 724.00,600.00"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="793.60,212.00 793.25,209.55 792.20,207.80 790.45,206.75 788.00,206.40"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="13.89" length="24.00" shape="793.60,212.00 793.60,188.00"/>
        <lane id=":D0_1_1" index="1" speed="13.89" length="24.00" shape="796.80,212.00 796.80,188.00"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="9.84" length="6.30" shape="800.00,212.00 800.71,205.74"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" speed="9.84" length="15.70" shape="800.71,205.74 800.75,205.35 803.00,200.60 806.75,197.75 812.00,196.80"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="6.51" length="9.03" shape="812.00,206.40 809.55,206.75 807.80,207.80 806.75,209.55 806.40,212.00"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="13.89" length="24.00" shape="812.00,206.40 788.00,206.40"/>
        <lane id=":D0_5_1" index="1" speed="13.89" length="24.00" shape="812.00,203.20 788.00,203.20"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="9.84" length="6.30" shape="812.00,200.00 805.74,199.29"/>
    </edge>
    <edge id=":D0_17" function="internal">
        <lane id=":D0_17_0" index="0" speed="9.84" length="15.70" shape="805.74,199.29 805.35,199.25 800.60,197.00 797.75,193.25 796.80,188.00"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="6.51" length="9.03" shape="806.40,188.00 806.75,190.45 807.80,192.20 809.55,193.25 812.00,193.60"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="13.89" length="24.00" shape="806.40,188.00 806.40,212.00"/>
        <lane id=":D0_9_1" index="1" speed="13.89" length="24.00" shape="803.20,188.00 803.20,212.00"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="9.84" length="6.30" shape="800.00,188.00 799.29,194.26"/>
    </edge>
    <edge id=":D0_18" function="internal">
        <lane id=":D0_18_0" index="0" speed="9.84" length="15.70" shape="799.29,194.26 799.25,194.65 797.00,199.40 793.25,202.25 788.00,203.20"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" speed="6.51" length="9.03" shape="788.00,193.60 790.45,193.25 792.20,192.20 793.25,190.45 793.60,188.00"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" speed="13.89" length="24.00" shape="788.00,193.60 812.00,193.60"/>
        <lane id=":D0_13_1" index="1" speed="13.89" length="24.00" shape="788.00,196.80 812.00,196.80"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="9.84" length="6.30" shape="788.00,200.00 794.26,200.71"/>
    </edge>
    <edge id=":D0_19" function="internal">
        <lane id=":D0_19_0" index="0" speed="9.84" length="15.70" shape="794.26,200.71 794.65,200.75 799.40,203.00 802.25,206.75 803.20,212.00"/>
    </edge>
    <edge id=":D0C0.120.00_0" function="internal">
        <lane id=":D0C0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="684.00,206.40 676.00,206.40"/>
        <lane id=":D0C0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="684.00,203.20 676.00,203.20"/>
        <lane id=":D0C0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="684.00,203.20 681.54,202.70 680.00,201.60 678.46,200.50 676.00,200.00"/>
    </edge>
    <edge id=":D0D1.120.00_0" function="internal">
        <lane id=":D0D1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="806.40,316.00 806.40,324.00"/>
        <lane id=":D0D1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="803.20,316.00 803.20,324.00"/>
        <lane id=":D0D1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="803.20,316.00 802.70,318.46 801.60,320.00 800.50,321.54 800.00,324.00"/>
    </edge>
    <edge id=":D0E0.120.00_0" function="internal">
        <lane id=":D0E0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="916.00,193.60 924.00,193.60"/>
        <lane id=":D0E0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="916.00,196.80 924.00,196.80"/>
        <lane id=":D0E0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="916.00,196.80 918.46,197.30 920.00,198.40 921.54,199.50 924.00,200.00"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="793.60,412.00 793.25,409.55 792.20,407.80 790.45,406.75 788.00,406.40"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="24.00" shape="793.60,412.00 793.60,388.00"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="24.00" shape="796.80,412.00 796.80,388.00"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="9.84" length="6.30" shape="800.00,412.00 800.71,405.74"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="9.84" length="15.70" shape="800.71,405.74 800.75,405.35 803.00,400.60 806.75,397.75 812.00,396.80"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="6.51" length="9.03" shape="812.00,406.40 809.55,406.75 807.80,407.80 806.75,409.55 806.40,412.00"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="13.89" length="24.00" shape="812.00,406.40 788.00,406.40"/>
        <lane id=":D1_5_1" index="1" speed="13.89" length="24.00" shape="812.00,403.20 788.00,403.20"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="9.84" length="6.30" shape="812.00,400.00 805.74,399.29"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="9.84" length="15.70" shape="805.74,399.29 805.35,399.25 800.60,397.00 797.75,393.25 796.80,388.00"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="6.51" length="9.03" shape="806.40,388.00 806.75,390.45 807.80,392.20 809.55,393.25 812.00,393.60"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="13.89" length="24.00" shape="806.40,388.00 806.40,412.00"/>
        <lane id=":D1_9_1" index="1" speed="13.89" length="24.00" shape="803.20,388.00 803.20,412.00"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="9.84" length="6.30" shape="800.00,388.00 799.29,394.26"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="9.84" length="15.70" shape="799.29,394.26 799.25,394.65 797.00,399.40 793.25,402.25 788.00,403.20"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="6.51" length="9.03" shape="788.00,393.60 790.45,393.25 792.20,392.20 793.25,390.45 793.60,388.00"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="13.89" length="24.00" shape="788.00,393.60 812.00,393.60"/>
        <lane id=":D1_13_1" index="1" speed="13.89" length="24.00" shape="788.00,396.80 812.00,396.80"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="9.84" length="6.30" shape="788.00,400.00 794.26,400.71"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="9.84" length="15.70" shape="794.26,400.71 794.65,400.75 799.40,403.00 802.25,406.75 803.20,412.00"/>
    </edge>
    <edge id=":D1C1.120.00_0" function="internal">
        <lane id=":D1C1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="684.00,406.40 676.00,406.40"/>
        <lane id=":D1C1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="684.00,403.20 676.00,403.20"/>
        <lane id=":D1C1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="684.00,403.20 681.54,402.70 680.00,401.60 678.46,400.50 676.00,400.00"/>
    </edge>
    <edge id=":D1D0.120.00_0" function="internal">
        <lane id=":D1D0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="793.60,284.00 793.60,276.00"/>
        <lane id=":D1D0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="796.80,284.00 796.80,276.00"/>
        <lane id=":D1D0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="796.80,284.00 797.30,281.54 798.40,280.00 799.50,278.46 800.00,276.00"/>
    </edge>
    <edge id=":D1D2.120.00_0" function="internal">
        <lane id=":D1D2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="806.40,516.00 806.40,524.00"/>
        <lane id=":D1D2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="803.20,516.00 803.20,524.00"/>
        <lane id=":D1D2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="803.20,516.00 802.70,518.46 801.60,520.00 800.50,521.54 800.00,524.00"/>
    </edge>
    <edge id=":D1E1.120.00_0" function="internal">
        <lane id=":D1E1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="916.00,393.60 924.00,393.60"/>
        <lane id=":D1E1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="916.00,396.80 924.00,396.80"/>
        <lane id=":D1E1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="916.00,396.80 918.46,397.30 920.00,398.40 921.54,399.50 924.00,400.00"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="793.60,612.00 793.25,609.55 792.20,607.80 790.45,606.75 788.00,606.40"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="24.00" shape="793.60,612.00 793.60,588.00"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="24.00" shape="796.80,612.00 796.80,588.00"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="9.84" length="6.30" shape="800.00,612.00 800.71,605.74"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="9.84" length="15.70" shape="800.71,605.74 800.75,605.35 803.00,600.60 806.75,597.75 812.00,596.80"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="6.51" length="9.03" shape="812.00,606.40 809.55,606.75 807.80,607.80 806.75,609.55 806.40,612.00"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="13.89" length="24.00" shape="812.00,606.40 788.00,606.40"/>
        <lane id=":D2_5_1" index="1" speed="13.89" length="24.00" shape="812.00,603.20 788.00,603.20"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="9.84" length="6.30" shape="812.00,600.00 805.74,599.29"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="9.84" length="15.70" shape="805.74,599.29 805.35,599.25 800.60,597.00 797.75,593.25 796.80,588.00"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="6.51" length="9.03" shape="806.40,588.00 806.75,590.45 807.80,592.20 809.55,593.25 812.00,593.60"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="13.89" length="24.00" shape="806.40,588.00 806.40,612.00"/>
        <lane id=":D2_9_1" index="1" speed="13.89" length="24.00" shape="803.20,588.00 803.20,612.00"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="9.84" length="6.30" shape="800.00,588.00 799.29,594.26"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="9.84" length="15.70" shape="799.29,594.26 799.25,594.65 797.00,599.40 793.25,602.25 788.00,603.20"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="6.51" length="9.03" shape="788.00,593.60 790.45,593.25 792.20,592.20 793.25,590.45 793.60,588.00"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="13.89" length="24.00" shape="788.00,593.60 812.00,593.60"/>
        <lane id=":D2_13_1" index="1" speed="13.89" length="24.00" shape="788.00,596.80 812.00,596.80"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="9.84" length="6.30" shape="788.00,600.00 794.26,600.71"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" speed="9.84" length="15.70" shape="794.26,600.71 794.65,600.75 799.40,603.00 802.25,606.75 803.20,612.00"/>
    </edge>
    <edge id=":D2C2.120.00_0" function="internal">
        <lane id=":D2C2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="684.00,606.40 676.00,606.40"/>
        <lane id=":D2C2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="684.00,603.20 676.00,603.20"/>
        <lane id=":D2C2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="684.00,603.20 681.54,602.70 680.00,601.60 678.46,600.50 676.00,600.00"/>
    </edge>
    <edge id=":D2D1.120.00_0" function="internal">
        <lane id=":D2D1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="793.60,484.00 793.60,476.00"/>
        <lane id=":D2D1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="796.80,484.00 796.80,476.00"/>
        <lane id=":D2D1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="796.80,484.00 797.30,481.54 798.40,480.00 799.50,478.46 800.00,476.00"/>
    </edge>
    <edge id=":D2E2.120.00_0" function="internal">
        <lane id=":D2E2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="916.00,593.60 924.00,593.60"/>
        <lane id=":D2E2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="916.00,596.80 924.00,596.80"/>
        <lane id=":D2E2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="916.00,596.80 918.46,597.30 920.00,598.40 921.54,599.50 924.00,600.00"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" shape="993.60,212.00 993.25,209.55 992.20,207.80 990.45,206.75 988.00,206.40"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="13.89" length="24.00" shape="993.60,212.00 993.60,188.00"/>
        <lane id=":E0_1_1" index="1" speed="13.89" length="24.00" shape="996.80,212.00 996.80,188.00"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="9.84" length="6.30" shape="1000.00,212.00 1000.71,205.74"/>
    </edge>
    <edge id=":E0_16" function="internal">
        <lane id=":E0_16_0" index="0" speed="9.84" length="15.70" shape="1000.71,205.74 1000.75,205.35 1003.00,200.60 1006.75,197.75 1012.00,196.80"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="6.51" length="9.03" shape="1012.00,206.40 1009.55,206.75 1007.80,207.80 1006.75,209.55 1006.40,212.00"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="13.89" length="24.00" shape="1012.00,206.40 988.00,206.40"/>
        <lane id=":E0_5_1" index="1" speed="13.89" length="24.00" shape="1012.00,203.20 988.00,203.20"/>
    </edge>
    <edge id=":E0_7" function="internal">
        <lane id=":E0_7_0" index="0" speed="9.84" length="6.30" shape="1012.00,200.00 1005.74,199.29"/>
    </edge>
    <edge id=":E0_17" function="internal">
        <lane id=":E0_17_0" index="0" speed="9.84" length="15.70" shape="1005.74,199.29 1005.35,199.25 1000.60,197.00 997.75,193.25 996.80,188.00"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="6.51" length="9.03" shape="1006.40,188.00 1006.75,190.45 1007.80,192.20 1009.55,193.25 1012.00,193.60"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" speed="13.89" length="24.00" shape="1006.40,188.00 1006.40,212.00"/>
        <lane id=":E0_9_1" index="1" speed="13.89" length="24.00" shape="1003.20,188.00 1003.20,212.00"/>
    </edge>
    <edge id=":E0_11" function="internal">
        <lane id=":E0_11_0" index="0" speed="9.84" length="6.30" shape="1000.00,188.00 999.29,194.26"/>
    </edge>
    <edge id=":E0_18" function="internal">
        <lane id=":E0_18_0" index="0" speed="9.84" length="15.70" shape="999.29,194.26 999.25,194.65 997.00,199.40 993.25,202.25 988.00,203.20"/>
    </edge>
    <edge id=":E0_12" function="internal">
        <lane id=":E0_12_0" index="0" speed="6.51" length="9.03" shape="988.00,193.60 990.45,193.25 992.20,192.20 993.25,190.45 993.60,188.00"/>
    </edge>
    <edge id=":E0_13" function="internal">
        <lane id=":E0_13_0" index="0" speed="13.89" length="24.00" shape="988.00,193.60 1012.00,193.60"/>
        <lane id=":E0_13_1" index="1" speed="13.89" length="24.00" shape="988.00,196.80 1012.00,196.80"/>
    </edge>
    <edge id=":E0_15" function="internal">
        <lane id=":E0_15_0" index="0" speed="9.84" length="6.30" shape="988.00,200.00 994.26,200.71"/>
    </edge>
    <edge id=":E0_19" function="internal">
        <lane id=":E0_19_0" index="0" speed="9.84" length="15.70" shape="994.26,200.71 994.65,200.75 999.40,203.00 1002.25,206.75 1003.20,212.00"/>
    </edge>
    <edge id=":E0D0.120.00_0" function="internal">
        <lane id=":E0D0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="884.00,206.40 876.00,206.40"/>
        <lane id=":E0D0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="884.00,203.20 876.00,203.20"/>
        <lane id=":E0D0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="884.00,203.20 881.54,202.70 880.00,201.60 878.46,200.50 876.00,200.00"/>
    </edge>
    <edge id=":E0E1.120.00_0" function="internal">
        <lane id=":E0E1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="1006.40,316.00 1006.40,324.00"/>
        <lane id=":E0E1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="1003.20,316.00 1003.20,324.00"/>
        <lane id=":E0E1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="1003.20,316.00 1002.70,318.46 1001.60,320.00 1000.50,321.54 1000.00,324.00"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" shape="993.60,412.00 993.25,409.55 992.20,407.80 990.45,406.75 988.00,406.40"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="24.00" shape="993.60,412.00 993.60,388.00"/>
        <lane id=":E1_1_1" index="1" speed="13.89" length="24.00" shape="996.80,412.00 996.80,388.00"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="9.84" length="6.30" shape="1000.00,412.00 1000.71,405.74"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" speed="9.84" length="15.70" shape="1000.71,405.74 1000.75,405.35 1003.00,400.60 1006.75,397.75 1012.00,396.80"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="6.51" length="9.03" shape="1012.00,406.40 1009.55,406.75 1007.80,407.80 1006.75,409.55 1006.40,412.00"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="13.89" length="24.00" shape="1012.00,406.40 988.00,406.40"/>
        <lane id=":E1_5_1" index="1" speed="13.89" length="24.00" shape="1012.00,403.20 988.00,403.20"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="9.84" length="6.30" shape="1012.00,400.00 1005.74,399.29"/>
    </edge>
    <edge id=":E1_17" function="internal">
        <lane id=":E1_17_0" index="0" speed="9.84" length="15.70" shape="1005.74,399.29 1005.35,399.25 1000.60,397.00 997.75,393.25 996.80,388.00"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="6.51" length="9.03" shape="1006.40,388.00 1006.75,390.45 1007.80,392.20 1009.55,393.25 1012.00,393.60"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="13.89" length="24.00" shape="1006.40,388.00 1006.40,412.00"/>
        <lane id=":E1_9_1" index="1" speed="13.89" length="24.00" shape="1003.20,388.00 1003.20,412.00"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="9.84" length="6.30" shape="1000.00,388.00 999.29,394.26"/>
    </edge>
    <edge id=":E1_18" function="internal">
        <lane id=":E1_18_0" index="0" speed="9.84" length="15.70" shape="999.29,394.26 999.25,394.65 997.00,399.40 993.25,402.25 988.00,403.20"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="6.51" length="9.03" shape="988.00,393.60 990.45,393.25 992.20,392.20 993.25,390.45 993.60,388.00"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="13.89" length="24.00" shape="988.00,393.60 1012.00,393.60"/>
        <lane id=":E1_13_1" index="1" speed="13.89" length="24.00" shape="988.00,396.80 1012.00,396.80"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="9.84" length="6.30" shape="988.00,400.00 994.26,400.71"/>
    </edge>
    <edge id=":E1_19" function="internal">
        <lane id=":E1_19_0" index="0" speed="9.84" length="15.70" shape="994.26,400.71 994.65,400.75 999.40,403.00 1002.25,406.75 1003.20,412.00"/>
    </edge>
    <edge id=":E1D1.120.00_0" function="internal">
        <lane id=":E1D1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="884.00,406.40 876.00,406.40"/>
        <lane id=":E1D1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="884.00,403.20 876.00,403.20"/>
        <lane id=":E1D1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="884.00,403.20 881.54,402.70 880.00,401.60 878.46,400.50 876.00,400.00"/>
    </edge>
    <edge id=":E1E0.120.00_0" function="internal">
        <lane id=":E1E0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="993.60,284.00 993.60,276.00"/>
        <lane id=":E1E0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="996.80,284.00 996.80,276.00"/>
        <lane id=":E1E0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="996.80,284.00 997.30,281.54 998.40,280.00 999.50,278.46 1000.00,276.00"/>
    </edge>
    <edge id=":E1E2.120.00_0" function="internal">
        <lane id=":E1E2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="1006.40,516.00 1006.40,524.00"/>
        <lane id=":E1E2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="1003.20,516.00 1003.20,524.00"/>
        <lane id=":E1E2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="1003.20,516.00 1002.70,518.46 1001.60,520.00 1000.50,521.54 1000.00,524.00"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" shape="993.60,612.00 993.25,609.55 992.20,607.80 990.45,606.75 988.00,606.40"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="24.00" shape="993.60,612.00 993.60,588.00"/>
        <lane id=":E2_1_1" index="1" speed="13.89" length="24.00" shape="996.80,612.00 996.80,588.00"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="9.84" length="6.30" shape="1000.00,612.00 1000.71,605.74"/>
    </edge>
    <edge id=":E2_16" function="internal">
        <lane id=":E2_16_0" index="0" speed="9.84" length="15.70" shape="1000.71,605.74 1000.75,605.35 1003.00,600.60 1006.75,597.75 1012.00,596.80"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="6.51" length="9.03" shape="1012.00,606.40 1009.55,606.75 1007.80,607.80 1006.75,609.55 1006.40,612.00"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="13.89" length="24.00" shape="1012.00,606.40 988.00,606.40"/>
        <lane id=":E2_5_1" index="1" speed="13.89" length="24.00" shape="1012.00,603.20 988.00,603.20"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="9.84" length="6.30" shape="1012.00,600.00 1005.74,599.29"/>
    </edge>
    <edge id=":E2_17" function="internal">
        <lane id=":E2_17_0" index="0" speed="9.84" length="15.70" shape="1005.74,599.29 1005.35,599.25 1000.60,597.00 997.75,593.25 996.80,588.00"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="6.51" length="9.03" shape="1006.40,588.00 1006.75,590.45 1007.80,592.20 1009.55,593.25 1012.00,593.60"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="13.89" length="24.00" shape="1006.40,588.00 1006.40,612.00"/>
        <lane id=":E2_9_1" index="1" speed="13.89" length="24.00" shape="1003.20,588.00 1003.20,612.00"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="9.84" length="6.30" shape="1000.00,588.00 999.29,594.26"/>
    </edge>
    <edge id=":E2_18" function="internal">
        <lane id=":E2_18_0" index="0" speed="9.84" length="15.70" shape="999.29,594.26 999.25,594.65 997.00,599.40 993.25,602.25 988.00,603.20"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="6.51" length="9.03" shape="988.00,593.60 990.45,593.25 992.20,592.20 993.25,590.45 993.60,588.00"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="13.89" length="24.00" shape="988.00,593.60 1012.00,593.60"/>
        <lane id=":E2_13_1" index="1" speed="13.89" length="24.00" shape="988.00,596.80 1012.00,596.80"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="9.84" length="6.30" shape="988.00,600.00 994.26,600.71"/>
    </edge>
    <edge id=":E2_19" function="internal">
        <lane id=":E2_19_0" index="0" speed="9.84" length="15.70" shape="994.26,600.71 994.65,600.75 999.40,603.00 1002.25,606.75 1003.20,612.00"/>
    </edge>
    <edge id=":E2D2.120.00_0" function="internal">
        <lane id=":E2D2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="884.00,606.40 876.00,606.40"/>
        <lane id=":E2D2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="884.00,603.20 876.00,603.20"/>
        <lane id=":E2D2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="884.00,603.20 881.54,602.70 880.00,601.60 878.46,600.50 876.00,600.00"/>
    </edge>
    <edge id=":E2E1.120.00_0" function="internal">
        <lane id=":E2E1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="993.60,484.00 993.60,476.00"/>
        <lane id=":E2E1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="996.80,484.00 996.80,476.00"/>
        <lane id=":E2E1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="996.80,484.00 997.30,481.54 998.40,480.00 999.50,478.46 1000.00,476.00"/>
    </edge>
    <edge id=":bottom0A0.120.00_0" function="internal">
        <lane id=":bottom0A0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="206.40,116.00 206.40,124.00"/>
        <lane id=":bottom0A0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="203.20,116.00 203.20,124.00"/>
        <lane id=":bottom0A0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="203.20,116.00 202.70,118.46 201.60,120.00 200.50,121.54 200.00,124.00"/>
    </edge>
    <edge id=":bottom1B0.120.00_0" function="internal">
        <lane id=":bottom1B0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="406.40,116.00 406.40,124.00"/>
        <lane id=":bottom1B0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="403.20,116.00 403.20,124.00"/>
        <lane id=":bottom1B0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="403.20,116.00 402.70,118.46 401.60,120.00 400.50,121.54 400.00,124.00"/>
    </edge>
    <edge id=":bottom2C0.120.00_0" function="internal">
        <lane id=":bottom2C0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="606.40,116.00 606.40,124.00"/>
        <lane id=":bottom2C0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="603.20,116.00 603.20,124.00"/>
        <lane id=":bottom2C0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="603.20,116.00 602.70,118.46 601.60,120.00 600.50,121.54 600.00,124.00"/>
    </edge>
    <edge id=":bottom3D0.120.00_0" function="internal">
        <lane id=":bottom3D0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="806.40,116.00 806.40,124.00"/>
        <lane id=":bottom3D0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="803.20,116.00 803.20,124.00"/>
        <lane id=":bottom3D0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="803.20,116.00 802.70,118.46 801.60,120.00 800.50,121.54 800.00,124.00"/>
    </edge>
    <edge id=":bottom4E0.120.00_0" function="internal">
        <lane id=":bottom4E0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="1006.40,116.00 1006.40,124.00"/>
        <lane id=":bottom4E0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="1003.20,116.00 1003.20,124.00"/>
        <lane id=":bottom4E0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="1003.20,116.00 1002.70,118.46 1001.60,120.00 1000.50,121.54 1000.00,124.00"/>
    </edge>
    <edge id=":left0A0.120.00_0" function="internal">
        <lane id=":left0A0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="116.00,193.60 124.00,193.60"/>
        <lane id=":left0A0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="116.00,196.80 124.00,196.80"/>
        <lane id=":left0A0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="116.00,196.80 118.46,197.30 120.00,198.40 121.54,199.50 124.00,200.00"/>
    </edge>
    <edge id=":left1A1.120.00_0" function="internal">
        <lane id=":left1A1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="116.00,393.60 124.00,393.60"/>
        <lane id=":left1A1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="116.00,396.80 124.00,396.80"/>
        <lane id=":left1A1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="116.00,396.80 118.46,397.30 120.00,398.40 121.54,399.50 124.00,400.00"/>
    </edge>
    <edge id=":left2A2.120.00_0" function="internal">
        <lane id=":left2A2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="116.00,593.60 124.00,593.60"/>
        <lane id=":left2A2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="116.00,596.80 124.00,596.80"/>
        <lane id=":left2A2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="116.00,596.80 118.46,597.30 120.00,598.40 121.54,599.50 124.00,600.00"/>
    </edge>
    <edge id=":right0E0.120.00_0" function="internal">
        <lane id=":right0E0.120.00_0_0" index="0" speed="13.89" length="8.27" shape="1084.00,206.40 1076.00,206.40"/>
        <lane id=":right0E0.120.00_0_1" index="1" speed="13.89" length="8.27" shape="1084.00,203.20 1076.00,203.20"/>
        <lane id=":right0E0.120.00_0_2" index="2" speed="13.89" length="8.27" shape="1084.00,203.20 1081.54,202.70 1080.00,201.60 1078.46,200.50 1076.00,200.00"/>
    </edge>
    <edge id=":right1E1.120.00_0" function="internal">
        <lane id=":right1E1.120.00_0_0" index="0" speed="13.89" length="8.27" shape="1084.00,406.40 1076.00,406.40"/>
        <lane id=":right1E1.120.00_0_1" index="1" speed="13.89" length="8.27" shape="1084.00,403.20 1076.00,403.20"/>
        <lane id=":right1E1.120.00_0_2" index="2" speed="13.89" length="8.27" shape="1084.00,403.20 1081.54,402.70 1080.00,401.60 1078.46,400.50 1076.00,400.00"/>
    </edge>
    <edge id=":right2E2.120.00_0" function="internal">
        <lane id=":right2E2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="1084.00,606.40 1076.00,606.40"/>
        <lane id=":right2E2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="1084.00,603.20 1076.00,603.20"/>
        <lane id=":right2E2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="1084.00,603.20 1081.54,602.70 1080.00,601.60 1078.46,600.50 1076.00,600.00"/>
    </edge>
    <edge id=":top0A2.120.00_0" function="internal">
        <lane id=":top0A2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="193.60,684.00 193.60,676.00"/>
        <lane id=":top0A2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="196.80,684.00 196.80,676.00"/>
        <lane id=":top0A2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="196.80,684.00 197.30,681.54 198.40,680.00 199.50,678.46 200.00,676.00"/>
    </edge>
    <edge id=":top1B2.120.00_0" function="internal">
        <lane id=":top1B2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="393.60,684.00 393.60,676.00"/>
        <lane id=":top1B2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="396.80,684.00 396.80,676.00"/>
        <lane id=":top1B2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="396.80,684.00 397.30,681.54 398.40,680.00 399.50,678.46 400.00,676.00"/>
    </edge>
    <edge id=":top2C2.120.00_0" function="internal">
        <lane id=":top2C2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="593.60,684.00 593.60,676.00"/>
        <lane id=":top2C2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="596.80,684.00 596.80,676.00"/>
        <lane id=":top2C2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="596.80,684.00 597.30,681.54 598.40,680.00 599.50,678.46 600.00,676.00"/>
    </edge>
    <edge id=":top3D2.120.00_0" function="internal">
        <lane id=":top3D2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="793.60,684.00 793.60,676.00"/>
        <lane id=":top3D2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="796.80,684.00 796.80,676.00"/>
        <lane id=":top3D2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="796.80,684.00 797.30,681.54 798.40,680.00 799.50,678.46 800.00,676.00"/>
    </edge>
    <edge id=":top4E2.120.00_0" function="internal">
        <lane id=":top4E2.120.00_0_0" index="0" speed="13.89" length="8.27" shape="993.60,684.00 993.60,676.00"/>
        <lane id=":top4E2.120.00_0_1" index="1" speed="13.89" length="8.27" shape="996.80,684.00 996.80,676.00"/>
        <lane id=":top4E2.120.00_0_2" index="2" speed="13.89" length="8.27" shape="996.80,684.00 997.30,681.54 998.40,680.00 999.50,678.46 1000.00,676.00"/>
    </edge>

    <edge id="A0A1" from="A0" to="A0A1.120.00" priority="-1" shape="201.60,200.00 201.60,320.00">
        <lane id="A0A1_0" index="0" speed="13.89" length="104.00" shape="206.40,212.00 206.40,316.00"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="104.00" shape="203.20,212.00 203.20,316.00"/>
    </edge>
    <edge id="A0A1.120.00" from="A0A1.120.00" to="A1" priority="-1" shape="198.40,320.00 198.40,400.00">
        <lane id="A0A1.120.00_0" index="0" speed="13.89" length="64.00" shape="206.40,324.00 206.40,388.00"/>
        <lane id="A0A1.120.00_1" index="1" speed="13.89" length="64.00" shape="203.20,324.00 203.20,388.00"/>
        <lane id="A0A1.120.00_2" index="2" speed="13.89" length="64.00" shape="200.00,324.00 200.00,388.00"/>
    </edge>
    <edge id="A0B0" from="A0" to="A0B0.120.00" priority="-1" shape="200.00,198.40 320.00,198.40">
        <lane id="A0B0_0" index="0" speed="13.89" length="104.00" shape="212.00,193.60 316.00,193.60"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="104.00" shape="212.00,196.80 316.00,196.80"/>
    </edge>
    <edge id="A0B0.120.00" from="A0B0.120.00" to="B0" priority="-1" shape="320.00,201.60 400.00,201.60">
        <lane id="A0B0.120.00_0" index="0" speed="13.89" length="64.00" shape="324.00,193.60 388.00,193.60"/>
        <lane id="A0B0.120.00_1" index="1" speed="13.89" length="64.00" shape="324.00,196.80 388.00,196.80"/>
        <lane id="A0B0.120.00_2" index="2" speed="13.89" length="64.00" shape="324.00,200.00 388.00,200.00"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1" shape="198.40,200.00 198.40,0.00">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="188.00" shape="193.60,188.00 193.60,0.00"/>
        <lane id="A0bottom0_1" index="1" speed="13.89" length="188.00" shape="196.80,188.00 196.80,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1" shape="200.00,201.60 0.00,201.60">
        <lane id="A0left0_0" index="0" speed="13.89" length="188.00" shape="188.00,206.40 0.00,206.40"/>
        <lane id="A0left0_1" index="1" speed="13.89" length="188.00" shape="188.00,203.20 0.00,203.20"/>
    </edge>
    <edge id="A1A0" from="A1" to="A1A0.120.00" priority="-1" shape="198.40,400.00 198.40,280.00">
        <lane id="A1A0_0" index="0" speed="13.89" length="104.00" shape="193.60,388.00 193.60,284.00"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="104.00" shape="196.80,388.00 196.80,284.00"/>
    </edge>
    <edge id="A1A0.120.00" from="A1A0.120.00" to="A0" priority="-1" shape="201.60,280.00 201.60,200.00">
        <lane id="A1A0.120.00_0" index="0" speed="13.89" length="64.00" shape="193.60,276.00 193.60,212.00"/>
        <lane id="A1A0.120.00_1" index="1" speed="13.89" length="64.00" shape="196.80,276.00 196.80,212.00"/>
        <lane id="A1A0.120.00_2" index="2" speed="13.89" length="64.00" shape="200.00,276.00 200.00,212.00"/>
    </edge>
    <edge id="A1A2" from="A1" to="A1A2.120.00" priority="-1" shape="201.60,400.00 201.60,520.00">
        <lane id="A1A2_0" index="0" speed="13.89" length="104.00" shape="206.40,412.00 206.40,516.00"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="104.00" shape="203.20,412.00 203.20,516.00"/>
    </edge>
    <edge id="A1A2.120.00" from="A1A2.120.00" to="A2" priority="-1" shape="198.40,520.00 198.40,600.00">
        <lane id="A1A2.120.00_0" index="0" speed="13.89" length="64.00" shape="206.40,524.00 206.40,588.00"/>
        <lane id="A1A2.120.00_1" index="1" speed="13.89" length="64.00" shape="203.20,524.00 203.20,588.00"/>
        <lane id="A1A2.120.00_2" index="2" speed="13.89" length="64.00" shape="200.00,524.00 200.00,588.00"/>
    </edge>
    <edge id="A1B1" from="A1" to="A1B1.120.00" priority="-1" shape="200.00,398.40 320.00,398.40">
        <lane id="A1B1_0" index="0" speed="13.89" length="104.00" shape="212.00,393.60 316.00,393.60"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="104.00" shape="212.00,396.80 316.00,396.80"/>
    </edge>
    <edge id="A1B1.120.00" from="A1B1.120.00" to="B1" priority="-1" shape="320.00,401.60 400.00,401.60">
        <lane id="A1B1.120.00_0" index="0" speed="13.89" length="64.00" shape="324.00,393.60 388.00,393.60"/>
        <lane id="A1B1.120.00_1" index="1" speed="13.89" length="64.00" shape="324.00,396.80 388.00,396.80"/>
        <lane id="A1B1.120.00_2" index="2" speed="13.89" length="64.00" shape="324.00,400.00 388.00,400.00"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1" shape="200.00,401.60 0.00,401.60">
        <lane id="A1left1_0" index="0" speed="13.89" length="188.00" shape="188.00,406.40 0.00,406.40"/>
        <lane id="A1left1_1" index="1" speed="13.89" length="188.00" shape="188.00,403.20 0.00,403.20"/>
    </edge>
    <edge id="A2A1" from="A2" to="A2A1.120.00" priority="-1" shape="198.40,600.00 198.40,480.00">
        <lane id="A2A1_0" index="0" speed="13.89" length="104.00" shape="193.60,588.00 193.60,484.00"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="104.00" shape="196.80,588.00 196.80,484.00"/>
    </edge>
    <edge id="A2A1.120.00" from="A2A1.120.00" to="A1" priority="-1" shape="201.60,480.00 201.60,400.00">
        <lane id="A2A1.120.00_0" index="0" speed="13.89" length="64.00" shape="193.60,476.00 193.60,412.00"/>
        <lane id="A2A1.120.00_1" index="1" speed="13.89" length="64.00" shape="196.80,476.00 196.80,412.00"/>
        <lane id="A2A1.120.00_2" index="2" speed="13.89" length="64.00" shape="200.00,476.00 200.00,412.00"/>
    </edge>
    <edge id="A2B2" from="A2" to="A2B2.120.00" priority="-1" shape="200.00,598.40 320.00,598.40">
        <lane id="A2B2_0" index="0" speed="13.89" length="104.00" shape="212.00,593.60 316.00,593.60"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="104.00" shape="212.00,596.80 316.00,596.80"/>
    </edge>
    <edge id="A2B2.120.00" from="A2B2.120.00" to="B2" priority="-1" shape="320.00,601.60 400.00,601.60">
        <lane id="A2B2.120.00_0" index="0" speed="13.89" length="64.00" shape="324.00,593.60 388.00,593.60"/>
        <lane id="A2B2.120.00_1" index="1" speed="13.89" length="64.00" shape="324.00,596.80 388.00,596.80"/>
        <lane id="A2B2.120.00_2" index="2" speed="13.89" length="64.00" shape="324.00,600.00 388.00,600.00"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1" shape="200.00,601.60 0.00,601.60">
        <lane id="A2left2_0" index="0" speed="13.89" length="188.00" shape="188.00,606.40 0.00,606.40"/>
        <lane id="A2left2_1" index="1" speed="13.89" length="188.00" shape="188.00,603.20 0.00,603.20"/>
    </edge>
    <edge id="A2top0" from="A2" to="top0" priority="-1" shape="201.60,600.00 201.60,800.00">
        <lane id="A2top0_0" index="0" speed="13.89" length="188.00" shape="206.40,612.00 206.40,800.00"/>
        <lane id="A2top0_1" index="1" speed="13.89" length="188.00" shape="203.20,612.00 203.20,800.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="B0A0.120.00" priority="-1" shape="400.00,201.60 280.00,201.60">
        <lane id="B0A0_0" index="0" speed="13.89" length="104.00" shape="388.00,206.40 284.00,206.40"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="104.00" shape="388.00,203.20 284.00,203.20"/>
    </edge>
    <edge id="B0A0.120.00" from="B0A0.120.00" to="A0" priority="-1" shape="280.00,198.40 200.00,198.40">
        <lane id="B0A0.120.00_0" index="0" speed="13.89" length="64.00" shape="276.00,206.40 212.00,206.40"/>
        <lane id="B0A0.120.00_1" index="1" speed="13.89" length="64.00" shape="276.00,203.20 212.00,203.20"/>
        <lane id="B0A0.120.00_2" index="2" speed="13.89" length="64.00" shape="276.00,200.00 212.00,200.00"/>
    </edge>
    <edge id="B0B1" from="B0" to="B0B1.120.00" priority="-1" shape="401.60,200.00 401.60,320.00">
        <lane id="B0B1_0" index="0" speed="13.89" length="104.00" shape="406.40,212.00 406.40,316.00"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="104.00" shape="403.20,212.00 403.20,316.00"/>
    </edge>
    <edge id="B0B1.120.00" from="B0B1.120.00" to="B1" priority="-1" shape="398.40,320.00 398.40,400.00">
        <lane id="B0B1.120.00_0" index="0" speed="13.89" length="64.00" shape="406.40,324.00 406.40,388.00"/>
        <lane id="B0B1.120.00_1" index="1" speed="13.89" length="64.00" shape="403.20,324.00 403.20,388.00"/>
        <lane id="B0B1.120.00_2" index="2" speed="13.89" length="64.00" shape="400.00,324.00 400.00,388.00"/>
    </edge>
    <edge id="B0C0" from="B0" to="B0C0.120.00" priority="-1" shape="400.00,198.40 520.00,198.40">
        <lane id="B0C0_0" index="0" speed="13.89" length="104.00" shape="412.00,193.60 516.00,193.60"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="104.00" shape="412.00,196.80 516.00,196.80"/>
    </edge>
    <edge id="B0C0.120.00" from="B0C0.120.00" to="C0" priority="-1" shape="520.00,201.60 600.00,201.60">
        <lane id="B0C0.120.00_0" index="0" speed="13.89" length="64.00" shape="524.00,193.60 588.00,193.60"/>
        <lane id="B0C0.120.00_1" index="1" speed="13.89" length="64.00" shape="524.00,196.80 588.00,196.80"/>
        <lane id="B0C0.120.00_2" index="2" speed="13.89" length="64.00" shape="524.00,200.00 588.00,200.00"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1" shape="398.40,200.00 398.40,0.00">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="188.00" shape="393.60,188.00 393.60,0.00"/>
        <lane id="B0bottom1_1" index="1" speed="13.89" length="188.00" shape="396.80,188.00 396.80,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="B1A1.120.00" priority="-1" shape="400.00,401.60 280.00,401.60">
        <lane id="B1A1_0" index="0" speed="13.89" length="104.00" shape="388.00,406.40 284.00,406.40"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="104.00" shape="388.00,403.20 284.00,403.20"/>
    </edge>
    <edge id="B1A1.120.00" from="B1A1.120.00" to="A1" priority="-1" shape="280.00,398.40 200.00,398.40">
        <lane id="B1A1.120.00_0" index="0" speed="13.89" length="64.00" shape="276.00,406.40 212.00,406.40"/>
        <lane id="B1A1.120.00_1" index="1" speed="13.89" length="64.00" shape="276.00,403.20 212.00,403.20"/>
        <lane id="B1A1.120.00_2" index="2" speed="13.89" length="64.00" shape="276.00,400.00 212.00,400.00"/>
    </edge>
    <edge id="B1B0" from="B1" to="B1B0.120.00" priority="-1" shape="398.40,400.00 398.40,280.00">
        <lane id="B1B0_0" index="0" speed="13.89" length="104.00" shape="393.60,388.00 393.60,284.00"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="104.00" shape="396.80,388.00 396.80,284.00"/>
    </edge>
    <edge id="B1B0.120.00" from="B1B0.120.00" to="B0" priority="-1" shape="401.60,280.00 401.60,200.00">
        <lane id="B1B0.120.00_0" index="0" speed="13.89" length="64.00" shape="393.60,276.00 393.60,212.00"/>
        <lane id="B1B0.120.00_1" index="1" speed="13.89" length="64.00" shape="396.80,276.00 396.80,212.00"/>
        <lane id="B1B0.120.00_2" index="2" speed="13.89" length="64.00" shape="400.00,276.00 400.00,212.00"/>
    </edge>
    <edge id="B1B2" from="B1" to="B1B2.120.00" priority="-1" shape="401.60,400.00 401.60,520.00">
        <lane id="B1B2_0" index="0" speed="13.89" length="104.00" shape="406.40,412.00 406.40,516.00"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="104.00" shape="403.20,412.00 403.20,516.00"/>
    </edge>
    <edge id="B1B2.120.00" from="B1B2.120.00" to="B2" priority="-1" shape="398.40,520.00 398.40,600.00">
        <lane id="B1B2.120.00_0" index="0" speed="13.89" length="64.00" shape="406.40,524.00 406.40,588.00"/>
        <lane id="B1B2.120.00_1" index="1" speed="13.89" length="64.00" shape="403.20,524.00 403.20,588.00"/>
        <lane id="B1B2.120.00_2" index="2" speed="13.89" length="64.00" shape="400.00,524.00 400.00,588.00"/>
    </edge>
    <edge id="B1C1" from="B1" to="B1C1.120.00" priority="-1" shape="400.00,398.40 520.00,398.40">
        <lane id="B1C1_0" index="0" speed="13.89" length="104.00" shape="412.00,393.60 516.00,393.60"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="104.00" shape="412.00,396.80 516.00,396.80"/>
    </edge>
    <edge id="B1C1.120.00" from="B1C1.120.00" to="C1" priority="-1" shape="520.00,401.60 600.00,401.60">
        <lane id="B1C1.120.00_0" index="0" speed="13.89" length="64.00" shape="524.00,393.60 588.00,393.60"/>
        <lane id="B1C1.120.00_1" index="1" speed="13.89" length="64.00" shape="524.00,396.80 588.00,396.80"/>
        <lane id="B1C1.120.00_2" index="2" speed="13.89" length="64.00" shape="524.00,400.00 588.00,400.00"/>
    </edge>
    <edge id="B2A2" from="B2" to="B2A2.120.00" priority="-1" shape="400.00,601.60 280.00,601.60">
        <lane id="B2A2_0" index="0" speed="13.89" length="104.00" shape="388.00,606.40 284.00,606.40"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="104.00" shape="388.00,603.20 284.00,603.20"/>
    </edge>
    <edge id="B2A2.120.00" from="B2A2.120.00" to="A2" priority="-1" shape="280.00,598.40 200.00,598.40">
        <lane id="B2A2.120.00_0" index="0" speed="13.89" length="64.00" shape="276.00,606.40 212.00,606.40"/>
        <lane id="B2A2.120.00_1" index="1" speed="13.89" length="64.00" shape="276.00,603.20 212.00,603.20"/>
        <lane id="B2A2.120.00_2" index="2" speed="13.89" length="64.00" shape="276.00,600.00 212.00,600.00"/>
    </edge>
    <edge id="B2B1" from="B2" to="B2B1.120.00" priority="-1" shape="398.40,600.00 398.40,480.00">
        <lane id="B2B1_0" index="0" speed="13.89" length="104.00" shape="393.60,588.00 393.60,484.00"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="104.00" shape="396.80,588.00 396.80,484.00"/>
    </edge>
    <edge id="B2B1.120.00" from="B2B1.120.00" to="B1" priority="-1" shape="401.60,480.00 401.60,400.00">
        <lane id="B2B1.120.00_0" index="0" speed="13.89" length="64.00" shape="393.60,476.00 393.60,412.00"/>
        <lane id="B2B1.120.00_1" index="1" speed="13.89" length="64.00" shape="396.80,476.00 396.80,412.00"/>
        <lane id="B2B1.120.00_2" index="2" speed="13.89" length="64.00" shape="400.00,476.00 400.00,412.00"/>
    </edge>
    <edge id="B2C2" from="B2" to="B2C2.120.00" priority="-1" shape="400.00,598.40 520.00,598.40">
        <lane id="B2C2_0" index="0" speed="13.89" length="104.00" shape="412.00,593.60 516.00,593.60"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="104.00" shape="412.00,596.80 516.00,596.80"/>
    </edge>
    <edge id="B2C2.120.00" from="B2C2.120.00" to="C2" priority="-1" shape="520.00,601.60 600.00,601.60">
        <lane id="B2C2.120.00_0" index="0" speed="13.89" length="64.00" shape="524.00,593.60 588.00,593.60"/>
        <lane id="B2C2.120.00_1" index="1" speed="13.89" length="64.00" shape="524.00,596.80 588.00,596.80"/>
        <lane id="B2C2.120.00_2" index="2" speed="13.89" length="64.00" shape="524.00,600.00 588.00,600.00"/>
    </edge>
    <edge id="B2top1" from="B2" to="top1" priority="-1" shape="401.60,600.00 401.60,800.00">
        <lane id="B2top1_0" index="0" speed="13.89" length="188.00" shape="406.40,612.00 406.40,800.00"/>
        <lane id="B2top1_1" index="1" speed="13.89" length="188.00" shape="403.20,612.00 403.20,800.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="C0B0.120.00" priority="-1" shape="600.00,201.60 480.00,201.60">
        <lane id="C0B0_0" index="0" speed="13.89" length="104.00" shape="588.00,206.40 484.00,206.40"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="104.00" shape="588.00,203.20 484.00,203.20"/>
    </edge>
    <edge id="C0B0.120.00" from="C0B0.120.00" to="B0" priority="-1" shape="480.00,198.40 400.00,198.40">
        <lane id="C0B0.120.00_0" index="0" speed="13.89" length="64.00" shape="476.00,206.40 412.00,206.40"/>
        <lane id="C0B0.120.00_1" index="1" speed="13.89" length="64.00" shape="476.00,203.20 412.00,203.20"/>
        <lane id="C0B0.120.00_2" index="2" speed="13.89" length="64.00" shape="476.00,200.00 412.00,200.00"/>
    </edge>
    <edge id="C0C1" from="C0" to="C0C1.120.00" priority="-1" shape="601.60,200.00 601.60,320.00">
        <lane id="C0C1_0" index="0" speed="13.89" length="104.00" shape="606.40,212.00 606.40,316.00"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="104.00" shape="603.20,212.00 603.20,316.00"/>
    </edge>
    <edge id="C0C1.120.00" from="C0C1.120.00" to="C1" priority="-1" shape="598.40,320.00 598.40,400.00">
        <lane id="C0C1.120.00_0" index="0" speed="13.89" length="64.00" shape="606.40,324.00 606.40,388.00"/>
        <lane id="C0C1.120.00_1" index="1" speed="13.89" length="64.00" shape="603.20,324.00 603.20,388.00"/>
        <lane id="C0C1.120.00_2" index="2" speed="13.89" length="64.00" shape="600.00,324.00 600.00,388.00"/>
    </edge>
    <edge id="C0D0" from="C0" to="C0D0.120.00" priority="-1" shape="600.00,198.40 720.00,198.40">
        <lane id="C0D0_0" index="0" speed="13.89" length="104.00" shape="612.00,193.60 716.00,193.60"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="104.00" shape="612.00,196.80 716.00,196.80"/>
    </edge>
    <edge id="C0D0.120.00" from="C0D0.120.00" to="D0" priority="-1" shape="720.00,201.60 800.00,201.60">
        <lane id="C0D0.120.00_0" index="0" speed="13.89" length="64.00" shape="724.00,193.60 788.00,193.60"/>
        <lane id="C0D0.120.00_1" index="1" speed="13.89" length="64.00" shape="724.00,196.80 788.00,196.80"/>
        <lane id="C0D0.120.00_2" index="2" speed="13.89" length="64.00" shape="724.00,200.00 788.00,200.00"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1" shape="598.40,200.00 598.40,0.00">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="188.00" shape="593.60,188.00 593.60,0.00"/>
        <lane id="C0bottom2_1" index="1" speed="13.89" length="188.00" shape="596.80,188.00 596.80,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="C1B1.120.00" priority="-1" shape="600.00,401.60 480.00,401.60">
        <lane id="C1B1_0" index="0" speed="13.89" length="104.00" shape="588.00,406.40 484.00,406.40"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="104.00" shape="588.00,403.20 484.00,403.20"/>
    </edge>
    <edge id="C1B1.120.00" from="C1B1.120.00" to="B1" priority="-1" shape="480.00,398.40 400.00,398.40">
        <lane id="C1B1.120.00_0" index="0" speed="13.89" length="64.00" shape="476.00,406.40 412.00,406.40"/>
        <lane id="C1B1.120.00_1" index="1" speed="13.89" length="64.00" shape="476.00,403.20 412.00,403.20"/>
        <lane id="C1B1.120.00_2" index="2" speed="13.89" length="64.00" shape="476.00,400.00 412.00,400.00"/>
    </edge>
    <edge id="C1C0" from="C1" to="C1C0.120.00" priority="-1" shape="598.40,400.00 598.40,280.00">
        <lane id="C1C0_0" index="0" speed="13.89" length="104.00" shape="593.60,388.00 593.60,284.00"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="104.00" shape="596.80,388.00 596.80,284.00"/>
    </edge>
    <edge id="C1C0.120.00" from="C1C0.120.00" to="C0" priority="-1" shape="601.60,280.00 601.60,200.00">
        <lane id="C1C0.120.00_0" index="0" speed="13.89" length="64.00" shape="593.60,276.00 593.60,212.00"/>
        <lane id="C1C0.120.00_1" index="1" speed="13.89" length="64.00" shape="596.80,276.00 596.80,212.00"/>
        <lane id="C1C0.120.00_2" index="2" speed="13.89" length="64.00" shape="600.00,276.00 600.00,212.00"/>
    </edge>
    <edge id="C1C2" from="C1" to="C1C2.120.00" priority="-1" shape="601.60,400.00 601.60,520.00">
        <lane id="C1C2_0" index="0" speed="13.89" length="104.00" shape="606.40,412.00 606.40,516.00"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="104.00" shape="603.20,412.00 603.20,516.00"/>
    </edge>
    <edge id="C1C2.120.00" from="C1C2.120.00" to="C2" priority="-1" shape="598.40,520.00 598.40,600.00">
        <lane id="C1C2.120.00_0" index="0" speed="13.89" length="64.00" shape="606.40,524.00 606.40,588.00"/>
        <lane id="C1C2.120.00_1" index="1" speed="13.89" length="64.00" shape="603.20,524.00 603.20,588.00"/>
        <lane id="C1C2.120.00_2" index="2" speed="13.89" length="64.00" shape="600.00,524.00 600.00,588.00"/>
    </edge>
    <edge id="C1D1" from="C1" to="C1D1.120.00" priority="-1" shape="600.00,398.40 720.00,398.40">
        <lane id="C1D1_0" index="0" speed="13.89" length="104.00" shape="612.00,393.60 716.00,393.60"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="104.00" shape="612.00,396.80 716.00,396.80"/>
    </edge>
    <edge id="C1D1.120.00" from="C1D1.120.00" to="D1" priority="-1" shape="720.00,401.60 800.00,401.60">
        <lane id="C1D1.120.00_0" index="0" speed="13.89" length="64.00" shape="724.00,393.60 788.00,393.60"/>
        <lane id="C1D1.120.00_1" index="1" speed="13.89" length="64.00" shape="724.00,396.80 788.00,396.80"/>
        <lane id="C1D1.120.00_2" index="2" speed="13.89" length="64.00" shape="724.00,400.00 788.00,400.00"/>
    </edge>
    <edge id="C2B2" from="C2" to="C2B2.120.00" priority="-1" shape="600.00,601.60 480.00,601.60">
        <lane id="C2B2_0" index="0" speed="13.89" length="104.00" shape="588.00,606.40 484.00,606.40"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="104.00" shape="588.00,603.20 484.00,603.20"/>
    </edge>
    <edge id="C2B2.120.00" from="C2B2.120.00" to="B2" priority="-1" shape="480.00,598.40 400.00,598.40">
        <lane id="C2B2.120.00_0" index="0" speed="13.89" length="64.00" shape="476.00,606.40 412.00,606.40"/>
        <lane id="C2B2.120.00_1" index="1" speed="13.89" length="64.00" shape="476.00,603.20 412.00,603.20"/>
        <lane id="C2B2.120.00_2" index="2" speed="13.89" length="64.00" shape="476.00,600.00 412.00,600.00"/>
    </edge>
    <edge id="C2C1" from="C2" to="C2C1.120.00" priority="-1" shape="598.40,600.00 598.40,480.00">
        <lane id="C2C1_0" index="0" speed="13.89" length="104.00" shape="593.60,588.00 593.60,484.00"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="104.00" shape="596.80,588.00 596.80,484.00"/>
    </edge>
    <edge id="C2C1.120.00" from="C2C1.120.00" to="C1" priority="-1" shape="601.60,480.00 601.60,400.00">
        <lane id="C2C1.120.00_0" index="0" speed="13.89" length="64.00" shape="593.60,476.00 593.60,412.00"/>
        <lane id="C2C1.120.00_1" index="1" speed="13.89" length="64.00" shape="596.80,476.00 596.80,412.00"/>
        <lane id="C2C1.120.00_2" index="2" speed="13.89" length="64.00" shape="600.00,476.00 600.00,412.00"/>
    </edge>
    <edge id="C2D2" from="C2" to="C2D2.120.00" priority="-1" shape="600.00,598.40 720.00,598.40">
        <lane id="C2D2_0" index="0" speed="13.89" length="104.00" shape="612.00,593.60 716.00,593.60"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="104.00" shape="612.00,596.80 716.00,596.80"/>
    </edge>
    <edge id="C2D2.120.00" from="C2D2.120.00" to="D2" priority="-1" shape="720.00,601.60 800.00,601.60">
        <lane id="C2D2.120.00_0" index="0" speed="13.89" length="64.00" shape="724.00,593.60 788.00,593.60"/>
        <lane id="C2D2.120.00_1" index="1" speed="13.89" length="64.00" shape="724.00,596.80 788.00,596.80"/>
        <lane id="C2D2.120.00_2" index="2" speed="13.89" length="64.00" shape="724.00,600.00 788.00,600.00"/>
    </edge>
    <edge id="C2top2" from="C2" to="top2" priority="-1" shape="601.60,600.00 601.60,800.00">
        <lane id="C2top2_0" index="0" speed="13.89" length="188.00" shape="606.40,612.00 606.40,800.00"/>
        <lane id="C2top2_1" index="1" speed="13.89" length="188.00" shape="603.20,612.00 603.20,800.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="D0C0.120.00" priority="-1" shape="800.00,201.60 680.00,201.60">
        <lane id="D0C0_0" index="0" speed="13.89" length="104.00" shape="788.00,206.40 684.00,206.40"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="104.00" shape="788.00,203.20 684.00,203.20"/>
    </edge>
    <edge id="D0C0.120.00" from="D0C0.120.00" to="C0" priority="-1" shape="680.00,198.40 600.00,198.40">
        <lane id="D0C0.120.00_0" index="0" speed="13.89" length="64.00" shape="676.00,206.40 612.00,206.40"/>
        <lane id="D0C0.120.00_1" index="1" speed="13.89" length="64.00" shape="676.00,203.20 612.00,203.20"/>
        <lane id="D0C0.120.00_2" index="2" speed="13.89" length="64.00" shape="676.00,200.00 612.00,200.00"/>
    </edge>
    <edge id="D0D1" from="D0" to="D0D1.120.00" priority="-1" shape="801.60,200.00 801.60,320.00">
        <lane id="D0D1_0" index="0" speed="13.89" length="104.00" shape="806.40,212.00 806.40,316.00"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="104.00" shape="803.20,212.00 803.20,316.00"/>
    </edge>
    <edge id="D0D1.120.00" from="D0D1.120.00" to="D1" priority="-1" shape="798.40,320.00 798.40,400.00">
        <lane id="D0D1.120.00_0" index="0" speed="13.89" length="64.00" shape="806.40,324.00 806.40,388.00"/>
        <lane id="D0D1.120.00_1" index="1" speed="13.89" length="64.00" shape="803.20,324.00 803.20,388.00"/>
        <lane id="D0D1.120.00_2" index="2" speed="13.89" length="64.00" shape="800.00,324.00 800.00,388.00"/>
    </edge>
    <edge id="D0E0" from="D0" to="D0E0.120.00" priority="-1" shape="800.00,198.40 920.00,198.40">
        <lane id="D0E0_0" index="0" speed="13.89" length="104.00" shape="812.00,193.60 916.00,193.60"/>
        <lane id="D0E0_1" index="1" speed="13.89" length="104.00" shape="812.00,196.80 916.00,196.80"/>
    </edge>
    <edge id="D0E0.120.00" from="D0E0.120.00" to="E0" priority="-1" shape="920.00,201.60 1000.00,201.60">
        <lane id="D0E0.120.00_0" index="0" speed="13.89" length="64.00" shape="924.00,193.60 988.00,193.60"/>
        <lane id="D0E0.120.00_1" index="1" speed="13.89" length="64.00" shape="924.00,196.80 988.00,196.80"/>
        <lane id="D0E0.120.00_2" index="2" speed="13.89" length="64.00" shape="924.00,200.00 988.00,200.00"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1" shape="798.40,200.00 798.40,0.00">
        <lane id="D0bottom3_0" index="0" speed="13.89" length="188.00" shape="793.60,188.00 793.60,0.00"/>
        <lane id="D0bottom3_1" index="1" speed="13.89" length="188.00" shape="796.80,188.00 796.80,0.00"/>
    </edge>
    <edge id="D1C1" from="D1" to="D1C1.120.00" priority="-1" shape="800.00,401.60 680.00,401.60">
        <lane id="D1C1_0" index="0" speed="13.89" length="104.00" shape="788.00,406.40 684.00,406.40"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="104.00" shape="788.00,403.20 684.00,403.20"/>
    </edge>
    <edge id="D1C1.120.00" from="D1C1.120.00" to="C1" priority="-1" shape="680.00,398.40 600.00,398.40">
        <lane id="D1C1.120.00_0" index="0" speed="13.89" length="64.00" shape="676.00,406.40 612.00,406.40"/>
        <lane id="D1C1.120.00_1" index="1" speed="13.89" length="64.00" shape="676.00,403.20 612.00,403.20"/>
        <lane id="D1C1.120.00_2" index="2" speed="13.89" length="64.00" shape="676.00,400.00 612.00,400.00"/>
    </edge>
    <edge id="D1D0" from="D1" to="D1D0.120.00" priority="-1" shape="798.40,400.00 798.40,280.00">
        <lane id="D1D0_0" index="0" speed="13.89" length="104.00" shape="793.60,388.00 793.60,284.00"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="104.00" shape="796.80,388.00 796.80,284.00"/>
    </edge>
    <edge id="D1D0.120.00" from="D1D0.120.00" to="D0" priority="-1" shape="801.60,280.00 801.60,200.00">
        <lane id="D1D0.120.00_0" index="0" speed="13.89" length="64.00" shape="793.60,276.00 793.60,212.00"/>
        <lane id="D1D0.120.00_1" index="1" speed="13.89" length="64.00" shape="796.80,276.00 796.80,212.00"/>
        <lane id="D1D0.120.00_2" index="2" speed="13.89" length="64.00" shape="800.00,276.00 800.00,212.00"/>
    </edge>
    <edge id="D1D2" from="D1" to="D1D2.120.00" priority="-1" shape="801.60,400.00 801.60,520.00">
        <lane id="D1D2_0" index="0" speed="13.89" length="104.00" shape="806.40,412.00 806.40,516.00"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="104.00" shape="803.20,412.00 803.20,516.00"/>
    </edge>
    <edge id="D1D2.120.00" from="D1D2.120.00" to="D2" priority="-1" shape="798.40,520.00 798.40,600.00">
        <lane id="D1D2.120.00_0" index="0" speed="13.89" length="64.00" shape="806.40,524.00 806.40,588.00"/>
        <lane id="D1D2.120.00_1" index="1" speed="13.89" length="64.00" shape="803.20,524.00 803.20,588.00"/>
        <lane id="D1D2.120.00_2" index="2" speed="13.89" length="64.00" shape="800.00,524.00 800.00,588.00"/>
    </edge>
    <edge id="D1E1" from="D1" to="D1E1.120.00" priority="-1" shape="800.00,398.40 920.00,398.40">
        <lane id="D1E1_0" index="0" speed="13.89" length="104.00" shape="812.00,393.60 916.00,393.60"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="104.00" shape="812.00,396.80 916.00,396.80"/>
    </edge>
    <edge id="D1E1.120.00" from="D1E1.120.00" to="E1" priority="-1" shape="920.00,401.60 1000.00,401.60">
        <lane id="D1E1.120.00_0" index="0" speed="13.89" length="64.00" shape="924.00,393.60 988.00,393.60"/>
        <lane id="D1E1.120.00_1" index="1" speed="13.89" length="64.00" shape="924.00,396.80 988.00,396.80"/>
        <lane id="D1E1.120.00_2" index="2" speed="13.89" length="64.00" shape="924.00,400.00 988.00,400.00"/>
    </edge>
    <edge id="D2C2" from="D2" to="D2C2.120.00" priority="-1" shape="800.00,601.60 680.00,601.60">
        <lane id="D2C2_0" index="0" speed="13.89" length="104.00" shape="788.00,606.40 684.00,606.40"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="104.00" shape="788.00,603.20 684.00,603.20"/>
    </edge>
    <edge id="D2C2.120.00" from="D2C2.120.00" to="C2" priority="-1" shape="680.00,598.40 600.00,598.40">
        <lane id="D2C2.120.00_0" index="0" speed="13.89" length="64.00" shape="676.00,606.40 612.00,606.40"/>
        <lane id="D2C2.120.00_1" index="1" speed="13.89" length="64.00" shape="676.00,603.20 612.00,603.20"/>
        <lane id="D2C2.120.00_2" index="2" speed="13.89" length="64.00" shape="676.00,600.00 612.00,600.00"/>
    </edge>
    <edge id="D2D1" from="D2" to="D2D1.120.00" priority="-1" shape="798.40,600.00 798.40,480.00">
        <lane id="D2D1_0" index="0" speed="13.89" length="104.00" shape="793.60,588.00 793.60,484.00"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="104.00" shape="796.80,588.00 796.80,484.00"/>
    </edge>
    <edge id="D2D1.120.00" from="D2D1.120.00" to="D1" priority="-1" shape="801.60,480.00 801.60,400.00">
        <lane id="D2D1.120.00_0" index="0" speed="13.89" length="64.00" shape="793.60,476.00 793.60,412.00"/>
        <lane id="D2D1.120.00_1" index="1" speed="13.89" length="64.00" shape="796.80,476.00 796.80,412.00"/>
        <lane id="D2D1.120.00_2" index="2" speed="13.89" length="64.00" shape="800.00,476.00 800.00,412.00"/>
    </edge>
    <edge id="D2E2" from="D2" to="D2E2.120.00" priority="-1" shape="800.00,598.40 920.00,598.40">
        <lane id="D2E2_0" index="0" speed="13.89" length="104.00" shape="812.00,593.60 916.00,593.60"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="104.00" shape="812.00,596.80 916.00,596.80"/>
    </edge>
    <edge id="D2E2.120.00" from="D2E2.120.00" to="E2" priority="-1" shape="920.00,601.60 1000.00,601.60">
        <lane id="D2E2.120.00_0" index="0" speed="13.89" length="64.00" shape="924.00,593.60 988.00,593.60"/>
        <lane id="D2E2.120.00_1" index="1" speed="13.89" length="64.00" shape="924.00,596.80 988.00,596.80"/>
        <lane id="D2E2.120.00_2" index="2" speed="13.89" length="64.00" shape="924.00,600.00 988.00,600.00"/>
    </edge>
    <edge id="D2top3" from="D2" to="top3" priority="-1" shape="801.60,600.00 801.60,800.00">
        <lane id="D2top3_0" index="0" speed="13.89" length="188.00" shape="806.40,612.00 806.40,800.00"/>
        <lane id="D2top3_1" index="1" speed="13.89" length="188.00" shape="803.20,612.00 803.20,800.00"/>
    </edge>
    <edge id="E0D0" from="E0" to="E0D0.120.00" priority="-1" shape="1000.00,201.60 880.00,201.60">
        <lane id="E0D0_0" index="0" speed="13.89" length="104.00" shape="988.00,206.40 884.00,206.40"/>
        <lane id="E0D0_1" index="1" speed="13.89" length="104.00" shape="988.00,203.20 884.00,203.20"/>
    </edge>
    <edge id="E0D0.120.00" from="E0D0.120.00" to="D0" priority="-1" shape="880.00,198.40 800.00,198.40">
        <lane id="E0D0.120.00_0" index="0" speed="13.89" length="64.00" shape="876.00,206.40 812.00,206.40"/>
        <lane id="E0D0.120.00_1" index="1" speed="13.89" length="64.00" shape="876.00,203.20 812.00,203.20"/>
        <lane id="E0D0.120.00_2" index="2" speed="13.89" length="64.00" shape="876.00,200.00 812.00,200.00"/>
    </edge>
    <edge id="E0E1" from="E0" to="E0E1.120.00" priority="-1" shape="1001.60,200.00 1001.60,320.00">
        <lane id="E0E1_0" index="0" speed="13.89" length="104.00" shape="1006.40,212.00 1006.40,316.00"/>
        <lane id="E0E1_1" index="1" speed="13.89" length="104.00" shape="1003.20,212.00 1003.20,316.00"/>
    </edge>
    <edge id="E0E1.120.00" from="E0E1.120.00" to="E1" priority="-1" shape="998.40,320.00 998.40,400.00">
        <lane id="E0E1.120.00_0" index="0" speed="13.89" length="64.00" shape="1006.40,324.00 1006.40,388.00"/>
        <lane id="E0E1.120.00_1" index="1" speed="13.89" length="64.00" shape="1003.20,324.00 1003.20,388.00"/>
        <lane id="E0E1.120.00_2" index="2" speed="13.89" length="64.00" shape="1000.00,324.00 1000.00,388.00"/>
    </edge>
    <edge id="E0bottom4" from="E0" to="bottom4" priority="-1" shape="998.40,200.00 998.40,0.00">
        <lane id="E0bottom4_0" index="0" speed="13.89" length="188.00" shape="993.60,188.00 993.60,0.00"/>
        <lane id="E0bottom4_1" index="1" speed="13.89" length="188.00" shape="996.80,188.00 996.80,0.00"/>
    </edge>
    <edge id="E0right0" from="E0" to="right0" priority="-1" shape="1000.00,198.40 1200.00,198.40">
        <lane id="E0right0_0" index="0" speed="13.89" length="188.00" shape="1012.00,193.60 1200.00,193.60"/>
        <lane id="E0right0_1" index="1" speed="13.89" length="188.00" shape="1012.00,196.80 1200.00,196.80"/>
    </edge>
    <edge id="E1D1" from="E1" to="E1D1.120.00" priority="-1" shape="1000.00,401.60 880.00,401.60">
        <lane id="E1D1_0" index="0" speed="13.89" length="104.00" shape="988.00,406.40 884.00,406.40"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="104.00" shape="988.00,403.20 884.00,403.20"/>
    </edge>
    <edge id="E1D1.120.00" from="E1D1.120.00" to="D1" priority="-1" shape="880.00,398.40 800.00,398.40">
        <lane id="E1D1.120.00_0" index="0" speed="13.89" length="64.00" shape="876.00,406.40 812.00,406.40"/>
        <lane id="E1D1.120.00_1" index="1" speed="13.89" length="64.00" shape="876.00,403.20 812.00,403.20"/>
        <lane id="E1D1.120.00_2" index="2" speed="13.89" length="64.00" shape="876.00,400.00 812.00,400.00"/>
    </edge>
    <edge id="E1E0" from="E1" to="E1E0.120.00" priority="-1" shape="998.40,400.00 998.40,280.00">
        <lane id="E1E0_0" index="0" speed="13.89" length="104.00" shape="993.60,388.00 993.60,284.00"/>
        <lane id="E1E0_1" index="1" speed="13.89" length="104.00" shape="996.80,388.00 996.80,284.00"/>
    </edge>
    <edge id="E1E0.120.00" from="E1E0.120.00" to="E0" priority="-1" shape="1001.60,280.00 1001.60,200.00">
        <lane id="E1E0.120.00_0" index="0" speed="13.89" length="64.00" shape="993.60,276.00 993.60,212.00"/>
        <lane id="E1E0.120.00_1" index="1" speed="13.89" length="64.00" shape="996.80,276.00 996.80,212.00"/>
        <lane id="E1E0.120.00_2" index="2" speed="13.89" length="64.00" shape="1000.00,276.00 1000.00,212.00"/>
    </edge>
    <edge id="E1E2" from="E1" to="E1E2.120.00" priority="-1" shape="1001.60,400.00 1001.60,520.00">
        <lane id="E1E2_0" index="0" speed="13.89" length="104.00" shape="1006.40,412.00 1006.40,516.00"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="104.00" shape="1003.20,412.00 1003.20,516.00"/>
    </edge>
    <edge id="E1E2.120.00" from="E1E2.120.00" to="E2" priority="-1" shape="998.40,520.00 998.40,600.00">
        <lane id="E1E2.120.00_0" index="0" speed="13.89" length="64.00" shape="1006.40,524.00 1006.40,588.00"/>
        <lane id="E1E2.120.00_1" index="1" speed="13.89" length="64.00" shape="1003.20,524.00 1003.20,588.00"/>
        <lane id="E1E2.120.00_2" index="2" speed="13.89" length="64.00" shape="1000.00,524.00 1000.00,588.00"/>
    </edge>
    <edge id="E1right1" from="E1" to="right1" priority="-1" shape="1000.00,398.40 1200.00,398.40">
        <lane id="E1right1_0" index="0" speed="13.89" length="188.00" shape="1012.00,393.60 1200.00,393.60"/>
        <lane id="E1right1_1" index="1" speed="13.89" length="188.00" shape="1012.00,396.80 1200.00,396.80"/>
    </edge>
    <edge id="E2D2" from="E2" to="E2D2.120.00" priority="-1" shape="1000.00,601.60 880.00,601.60">
        <lane id="E2D2_0" index="0" speed="13.89" length="104.00" shape="988.00,606.40 884.00,606.40"/>
        <lane id="E2D2_1" index="1" speed="13.89" length="104.00" shape="988.00,603.20 884.00,603.20"/>
    </edge>
    <edge id="E2D2.120.00" from="E2D2.120.00" to="D2" priority="-1" shape="880.00,598.40 800.00,598.40">
        <lane id="E2D2.120.00_0" index="0" speed="13.89" length="64.00" shape="876.00,606.40 812.00,606.40"/>
        <lane id="E2D2.120.00_1" index="1" speed="13.89" length="64.00" shape="876.00,603.20 812.00,603.20"/>
        <lane id="E2D2.120.00_2" index="2" speed="13.89" length="64.00" shape="876.00,600.00 812.00,600.00"/>
    </edge>
    <edge id="E2E1" from="E2" to="E2E1.120.00" priority="-1" shape="998.40,600.00 998.40,480.00">
        <lane id="E2E1_0" index="0" speed="13.89" length="104.00" shape="993.60,588.00 993.60,484.00"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="104.00" shape="996.80,588.00 996.80,484.00"/>
    </edge>
    <edge id="E2E1.120.00" from="E2E1.120.00" to="E1" priority="-1" shape="1001.60,480.00 1001.60,400.00">
        <lane id="E2E1.120.00_0" index="0" speed="13.89" length="64.00" shape="993.60,476.00 993.60,412.00"/>
        <lane id="E2E1.120.00_1" index="1" speed="13.89" length="64.00" shape="996.80,476.00 996.80,412.00"/>
        <lane id="E2E1.120.00_2" index="2" speed="13.89" length="64.00" shape="1000.00,476.00 1000.00,412.00"/>
    </edge>
    <edge id="E2right2" from="E2" to="right2" priority="-1" shape="1000.00,598.40 1200.00,598.40">
        <lane id="E2right2_0" index="0" speed="13.89" length="188.00" shape="1012.00,593.60 1200.00,593.60"/>
        <lane id="E2right2_1" index="1" speed="13.89" length="188.00" shape="1012.00,596.80 1200.00,596.80"/>
    </edge>
    <edge id="E2top4" from="E2" to="top4" priority="-1" shape="1001.60,600.00 1001.60,800.00">
        <lane id="E2top4_0" index="0" speed="13.89" length="188.00" shape="1006.40,612.00 1006.40,800.00"/>
        <lane id="E2top4_1" index="1" speed="13.89" length="188.00" shape="1003.20,612.00 1003.20,800.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="bottom0A0.120.00" priority="-1" shape="201.60,0.00 201.60,120.00">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="116.00" shape="206.40,0.00 206.40,116.00"/>
        <lane id="bottom0A0_1" index="1" speed="13.89" length="116.00" shape="203.20,0.00 203.20,116.00"/>
    </edge>
    <edge id="bottom0A0.120.00" from="bottom0A0.120.00" to="A0" priority="-1" shape="198.40,120.00 198.40,200.00">
        <lane id="bottom0A0.120.00_0" index="0" speed="13.89" length="64.00" shape="206.40,124.00 206.40,188.00"/>
        <lane id="bottom0A0.120.00_1" index="1" speed="13.89" length="64.00" shape="203.20,124.00 203.20,188.00"/>
        <lane id="bottom0A0.120.00_2" index="2" speed="13.89" length="64.00" shape="200.00,124.00 200.00,188.00"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="bottom1B0.120.00" priority="-1" shape="401.60,0.00 401.60,120.00">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="116.00" shape="406.40,0.00 406.40,116.00"/>
        <lane id="bottom1B0_1" index="1" speed="13.89" length="116.00" shape="403.20,0.00 403.20,116.00"/>
    </edge>
    <edge id="bottom1B0.120.00" from="bottom1B0.120.00" to="B0" priority="-1" shape="398.40,120.00 398.40,200.00">
        <lane id="bottom1B0.120.00_0" index="0" speed="13.89" length="64.00" shape="406.40,124.00 406.40,188.00"/>
        <lane id="bottom1B0.120.00_1" index="1" speed="13.89" length="64.00" shape="403.20,124.00 403.20,188.00"/>
        <lane id="bottom1B0.120.00_2" index="2" speed="13.89" length="64.00" shape="400.00,124.00 400.00,188.00"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="bottom2C0.120.00" priority="-1" shape="601.60,0.00 601.60,120.00">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="116.00" shape="606.40,0.00 606.40,116.00"/>
        <lane id="bottom2C0_1" index="1" speed="13.89" length="116.00" shape="603.20,0.00 603.20,116.00"/>
    </edge>
    <edge id="bottom2C0.120.00" from="bottom2C0.120.00" to="C0" priority="-1" shape="598.40,120.00 598.40,200.00">
        <lane id="bottom2C0.120.00_0" index="0" speed="13.89" length="64.00" shape="606.40,124.00 606.40,188.00"/>
        <lane id="bottom2C0.120.00_1" index="1" speed="13.89" length="64.00" shape="603.20,124.00 603.20,188.00"/>
        <lane id="bottom2C0.120.00_2" index="2" speed="13.89" length="64.00" shape="600.00,124.00 600.00,188.00"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="bottom3D0.120.00" priority="-1" shape="801.60,0.00 801.60,120.00">
        <lane id="bottom3D0_0" index="0" speed="13.89" length="116.00" shape="806.40,0.00 806.40,116.00"/>
        <lane id="bottom3D0_1" index="1" speed="13.89" length="116.00" shape="803.20,0.00 803.20,116.00"/>
    </edge>
    <edge id="bottom3D0.120.00" from="bottom3D0.120.00" to="D0" priority="-1" shape="798.40,120.00 798.40,200.00">
        <lane id="bottom3D0.120.00_0" index="0" speed="13.89" length="64.00" shape="806.40,124.00 806.40,188.00"/>
        <lane id="bottom3D0.120.00_1" index="1" speed="13.89" length="64.00" shape="803.20,124.00 803.20,188.00"/>
        <lane id="bottom3D0.120.00_2" index="2" speed="13.89" length="64.00" shape="800.00,124.00 800.00,188.00"/>
    </edge>
    <edge id="bottom4E0" from="bottom4" to="bottom4E0.120.00" priority="-1" shape="1001.60,0.00 1001.60,120.00">
        <lane id="bottom4E0_0" index="0" speed="13.89" length="116.00" shape="1006.40,0.00 1006.40,116.00"/>
        <lane id="bottom4E0_1" index="1" speed="13.89" length="116.00" shape="1003.20,0.00 1003.20,116.00"/>
    </edge>
    <edge id="bottom4E0.120.00" from="bottom4E0.120.00" to="E0" priority="-1" shape="998.40,120.00 998.40,200.00">
        <lane id="bottom4E0.120.00_0" index="0" speed="13.89" length="64.00" shape="1006.40,124.00 1006.40,188.00"/>
        <lane id="bottom4E0.120.00_1" index="1" speed="13.89" length="64.00" shape="1003.20,124.00 1003.20,188.00"/>
        <lane id="bottom4E0.120.00_2" index="2" speed="13.89" length="64.00" shape="1000.00,124.00 1000.00,188.00"/>
    </edge>
    <edge id="left0A0" from="left0" to="left0A0.120.00" priority="-1" shape="0.00,198.40 120.00,198.40">
        <lane id="left0A0_0" index="0" speed="13.89" length="116.00" shape="0.00,193.60 116.00,193.60"/>
        <lane id="left0A0_1" index="1" speed="13.89" length="116.00" shape="0.00,196.80 116.00,196.80"/>
    </edge>
    <edge id="left0A0.120.00" from="left0A0.120.00" to="A0" priority="-1" shape="120.00,201.60 200.00,201.60">
        <lane id="left0A0.120.00_0" index="0" speed="13.89" length="64.00" shape="124.00,193.60 188.00,193.60"/>
        <lane id="left0A0.120.00_1" index="1" speed="13.89" length="64.00" shape="124.00,196.80 188.00,196.80"/>
        <lane id="left0A0.120.00_2" index="2" speed="13.89" length="64.00" shape="124.00,200.00 188.00,200.00"/>
    </edge>
    <edge id="left1A1" from="left1" to="left1A1.120.00" priority="-1" shape="0.00,398.40 120.00,398.40">
        <lane id="left1A1_0" index="0" speed="13.89" length="116.00" shape="0.00,393.60 116.00,393.60"/>
        <lane id="left1A1_1" index="1" speed="13.89" length="116.00" shape="0.00,396.80 116.00,396.80"/>
    </edge>
    <edge id="left1A1.120.00" from="left1A1.120.00" to="A1" priority="-1" shape="120.00,401.60 200.00,401.60">
        <lane id="left1A1.120.00_0" index="0" speed="13.89" length="64.00" shape="124.00,393.60 188.00,393.60"/>
        <lane id="left1A1.120.00_1" index="1" speed="13.89" length="64.00" shape="124.00,396.80 188.00,396.80"/>
        <lane id="left1A1.120.00_2" index="2" speed="13.89" length="64.00" shape="124.00,400.00 188.00,400.00"/>
    </edge>
    <edge id="left2A2" from="left2" to="left2A2.120.00" priority="-1" shape="0.00,598.40 120.00,598.40">
        <lane id="left2A2_0" index="0" speed="13.89" length="116.00" shape="0.00,593.60 116.00,593.60"/>
        <lane id="left2A2_1" index="1" speed="13.89" length="116.00" shape="0.00,596.80 116.00,596.80"/>
    </edge>
    <edge id="left2A2.120.00" from="left2A2.120.00" to="A2" priority="-1" shape="120.00,601.60 200.00,601.60">
        <lane id="left2A2.120.00_0" index="0" speed="13.89" length="64.00" shape="124.00,593.60 188.00,593.60"/>
        <lane id="left2A2.120.00_1" index="1" speed="13.89" length="64.00" shape="124.00,596.80 188.00,596.80"/>
        <lane id="left2A2.120.00_2" index="2" speed="13.89" length="64.00" shape="124.00,600.00 188.00,600.00"/>
    </edge>
    <edge id="right0E0" from="right0" to="right0E0.120.00" priority="-1" shape="1200.00,201.60 1080.00,201.60">
        <lane id="right0E0_0" index="0" speed="13.89" length="116.00" shape="1200.00,206.40 1084.00,206.40"/>
        <lane id="right0E0_1" index="1" speed="13.89" length="116.00" shape="1200.00,203.20 1084.00,203.20"/>
    </edge>
    <edge id="right0E0.120.00" from="right0E0.120.00" to="E0" priority="-1" shape="1080.00,198.40 1000.00,198.40">
        <lane id="right0E0.120.00_0" index="0" speed="13.89" length="64.00" shape="1076.00,206.40 1012.00,206.40"/>
        <lane id="right0E0.120.00_1" index="1" speed="13.89" length="64.00" shape="1076.00,203.20 1012.00,203.20"/>
        <lane id="right0E0.120.00_2" index="2" speed="13.89" length="64.00" shape="1076.00,200.00 1012.00,200.00"/>
    </edge>
    <edge id="right1E1" from="right1" to="right1E1.120.00" priority="-1" shape="1200.00,401.60 1080.00,401.60">
        <lane id="right1E1_0" index="0" speed="13.89" length="116.00" shape="1200.00,406.40 1084.00,406.40"/>
        <lane id="right1E1_1" index="1" speed="13.89" length="116.00" shape="1200.00,403.20 1084.00,403.20"/>
    </edge>
    <edge id="right1E1.120.00" from="right1E1.120.00" to="E1" priority="-1" shape="1080.00,398.40 1000.00,398.40">
        <lane id="right1E1.120.00_0" index="0" speed="13.89" length="64.00" shape="1076.00,406.40 1012.00,406.40"/>
        <lane id="right1E1.120.00_1" index="1" speed="13.89" length="64.00" shape="1076.00,403.20 1012.00,403.20"/>
        <lane id="right1E1.120.00_2" index="2" speed="13.89" length="64.00" shape="1076.00,400.00 1012.00,400.00"/>
    </edge>
    <edge id="right2E2" from="right2" to="right2E2.120.00" priority="-1" shape="1200.00,601.60 1080.00,601.60">
        <lane id="right2E2_0" index="0" speed="13.89" length="116.00" shape="1200.00,606.40 1084.00,606.40"/>
        <lane id="right2E2_1" index="1" speed="13.89" length="116.00" shape="1200.00,603.20 1084.00,603.20"/>
    </edge>
    <edge id="right2E2.120.00" from="right2E2.120.00" to="E2" priority="-1" shape="1080.00,598.40 1000.00,598.40">
        <lane id="right2E2.120.00_0" index="0" speed="13.89" length="64.00" shape="1076.00,606.40 1012.00,606.40"/>
        <lane id="right2E2.120.00_1" index="1" speed="13.89" length="64.00" shape="1076.00,603.20 1012.00,603.20"/>
        <lane id="right2E2.120.00_2" index="2" speed="13.89" length="64.00" shape="1076.00,600.00 1012.00,600.00"/>
    </edge>
    <edge id="top0A2" from="top0" to="top0A2.120.00" priority="-1" shape="198.40,800.00 198.40,680.00">
        <lane id="top0A2_0" index="0" speed="13.89" length="116.00" shape="193.60,800.00 193.60,684.00"/>
        <lane id="top0A2_1" index="1" speed="13.89" length="116.00" shape="196.80,800.00 196.80,684.00"/>
    </edge>
    <edge id="top0A2.120.00" from="top0A2.120.00" to="A2" priority="-1" shape="201.60,680.00 201.60,600.00">
        <lane id="top0A2.120.00_0" index="0" speed="13.89" length="64.00" shape="193.60,676.00 193.60,612.00"/>
        <lane id="top0A2.120.00_1" index="1" speed="13.89" length="64.00" shape="196.80,676.00 196.80,612.00"/>
        <lane id="top0A2.120.00_2" index="2" speed="13.89" length="64.00" shape="200.00,676.00 200.00,612.00"/>
    </edge>
    <edge id="top1B2" from="top1" to="top1B2.120.00" priority="-1" shape="398.40,800.00 398.40,680.00">
        <lane id="top1B2_0" index="0" speed="13.89" length="116.00" shape="393.60,800.00 393.60,684.00"/>
        <lane id="top1B2_1" index="1" speed="13.89" length="116.00" shape="396.80,800.00 396.80,684.00"/>
    </edge>
    <edge id="top1B2.120.00" from="top1B2.120.00" to="B2" priority="-1" shape="401.60,680.00 401.60,600.00">
        <lane id="top1B2.120.00_0" index="0" speed="13.89" length="64.00" shape="393.60,676.00 393.60,612.00"/>
        <lane id="top1B2.120.00_1" index="1" speed="13.89" length="64.00" shape="396.80,676.00 396.80,612.00"/>
        <lane id="top1B2.120.00_2" index="2" speed="13.89" length="64.00" shape="400.00,676.00 400.00,612.00"/>
    </edge>
    <edge id="top2C2" from="top2" to="top2C2.120.00" priority="-1" shape="598.40,800.00 598.40,680.00">
        <lane id="top2C2_0" index="0" speed="13.89" length="116.00" shape="593.60,800.00 593.60,684.00"/>
        <lane id="top2C2_1" index="1" speed="13.89" length="116.00" shape="596.80,800.00 596.80,684.00"/>
    </edge>
    <edge id="top2C2.120.00" from="top2C2.120.00" to="C2" priority="-1" shape="601.60,680.00 601.60,600.00">
        <lane id="top2C2.120.00_0" index="0" speed="13.89" length="64.00" shape="593.60,676.00 593.60,612.00"/>
        <lane id="top2C2.120.00_1" index="1" speed="13.89" length="64.00" shape="596.80,676.00 596.80,612.00"/>
        <lane id="top2C2.120.00_2" index="2" speed="13.89" length="64.00" shape="600.00,676.00 600.00,612.00"/>
    </edge>
    <edge id="top3D2" from="top3" to="top3D2.120.00" priority="-1" shape="798.40,800.00 798.40,680.00">
        <lane id="top3D2_0" index="0" speed="13.89" length="116.00" shape="793.60,800.00 793.60,684.00"/>
        <lane id="top3D2_1" index="1" speed="13.89" length="116.00" shape="796.80,800.00 796.80,684.00"/>
    </edge>
    <edge id="top3D2.120.00" from="top3D2.120.00" to="D2" priority="-1" shape="801.60,680.00 801.60,600.00">
        <lane id="top3D2.120.00_0" index="0" speed="13.89" length="64.00" shape="793.60,676.00 793.60,612.00"/>
        <lane id="top3D2.120.00_1" index="1" speed="13.89" length="64.00" shape="796.80,676.00 796.80,612.00"/>
        <lane id="top3D2.120.00_2" index="2" speed="13.89" length="64.00" shape="800.00,676.00 800.00,612.00"/>
    </edge>
    <edge id="top4E2" from="top4" to="top4E2.120.00" priority="-1" shape="998.40,800.00 998.40,680.00">
        <lane id="top4E2_0" index="0" speed="13.89" length="116.00" shape="993.60,800.00 993.60,684.00"/>
        <lane id="top4E2_1" index="1" speed="13.89" length="116.00" shape="996.80,800.00 996.80,684.00"/>
    </edge>
    <edge id="top4E2.120.00" from="top4E2.120.00" to="E2" priority="-1" shape="1001.60,680.00 1001.60,600.00">
        <lane id="top4E2.120.00_0" index="0" speed="13.89" length="64.00" shape="993.60,676.00 993.60,612.00"/>
        <lane id="top4E2.120.00_1" index="1" speed="13.89" length="64.00" shape="996.80,676.00 996.80,612.00"/>
        <lane id="top4E2.120.00_2" index="2" speed="13.89" length="64.00" shape="1000.00,676.00 1000.00,612.00"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="200.00" y="200.00" incLanes="A1A0.120.00_0 A1A0.120.00_1 A1A0.120.00_2 B0A0.120.00_0 B0A0.120.00_1 B0A0.120.00_2 bottom0A0.120.00_0 bottom0A0.120.00_1 bottom0A0.120.00_2 left0A0.120.00_0 left0A0.120.00_1 left0A0.120.00_2" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_16_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_17_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_18_0 :A0_12_0 :A0_13_0 :A0_13_1 :A0_19_0" shape="192.00,212.00 208.00,212.00 208.44,209.78 209.00,209.00 209.78,208.44 210.78,208.11 212.00,208.00 212.00,192.00 209.78,191.56 209.00,191.00 208.44,190.22 208.11,189.22 208.00,188.00 192.00,188.00 191.56,190.22 191.00,191.00 190.22,191.56 189.22,191.89 188.00,192.00 188.00,208.00 190.22,208.44 191.00,209.00 191.56,209.78 191.89,210.78">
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
    <junction id="A0A1.120.00" type="priority" x="200.00" y="320.00" incLanes="A0A1_0 A0A1_1" intLanes=":A0A1.120.00_0_0 :A0A1.120.00_0_1 :A0A1.120.00_0_2" shape="198.40,324.00 208.00,324.00 208.00,316.00 201.60,316.00 200.77,319.03 199.23,320.97 198.64,322.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A0B0.120.00" type="priority" x="320.00" y="200.00" incLanes="A0B0_0 A0B0_1" intLanes=":A0B0.120.00_0_0 :A0B0.120.00_0_1 :A0B0.120.00_0_2" shape="324.00,201.60 324.00,192.00 316.00,192.00 316.00,198.40 319.03,199.23 320.97,200.77 322.21,201.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="200.00" y="400.00" incLanes="A2A1.120.00_0 A2A1.120.00_1 A2A1.120.00_2 B1A1.120.00_0 B1A1.120.00_1 B1A1.120.00_2 A0A1.120.00_0 A0A1.120.00_1 A0A1.120.00_2 left1A1.120.00_0 left1A1.120.00_1 left1A1.120.00_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_16_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_17_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_18_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_19_0" shape="192.00,412.00 208.00,412.00 208.44,409.78 209.00,409.00 209.78,408.44 210.78,408.11 212.00,408.00 212.00,392.00 209.78,391.56 209.00,391.00 208.44,390.22 208.11,389.22 208.00,388.00 192.00,388.00 191.56,390.22 191.00,391.00 190.22,391.56 189.22,391.89 188.00,392.00 188.00,408.00 190.22,408.44 191.00,409.00 191.56,409.78 191.89,410.78">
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
    <junction id="A1A0.120.00" type="priority" x="200.00" y="280.00" incLanes="A1A0_0 A1A0_1" intLanes=":A1A0.120.00_0_0 :A1A0.120.00_0_1 :A1A0.120.00_0_2" shape="192.00,284.00 198.40,284.00 199.23,280.97 200.77,279.03 201.36,277.79 201.60,276.00 192.00,276.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1A2.120.00" type="priority" x="200.00" y="520.00" incLanes="A1A2_0 A1A2_1" intLanes=":A1A2.120.00_0_0 :A1A2.120.00_0_1 :A1A2.120.00_0_2" shape="198.40,524.00 208.00,524.00 208.00,516.00 201.60,516.00 200.77,519.03 199.23,520.97 198.64,522.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1B1.120.00" type="priority" x="320.00" y="400.00" incLanes="A1B1_0 A1B1_1" intLanes=":A1B1.120.00_0_0 :A1B1.120.00_0_1 :A1B1.120.00_0_2" shape="324.00,401.60 324.00,392.00 316.00,392.00 316.00,398.40 319.03,399.23 320.97,400.77 322.21,401.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="200.00" y="600.00" incLanes="top0A2.120.00_0 top0A2.120.00_1 top0A2.120.00_2 B2A2.120.00_0 B2A2.120.00_1 B2A2.120.00_2 A1A2.120.00_0 A1A2.120.00_1 A1A2.120.00_2 left2A2.120.00_0 left2A2.120.00_1 left2A2.120.00_2" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_16_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_17_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_18_0 :A2_12_0 :A2_13_0 :A2_13_1 :A2_19_0" shape="192.00,612.00 208.00,612.00 208.44,609.78 209.00,609.00 209.78,608.44 210.78,608.11 212.00,608.00 212.00,592.00 209.78,591.56 209.00,591.00 208.44,590.22 208.11,589.22 208.00,588.00 192.00,588.00 191.56,590.22 191.00,591.00 190.22,591.56 189.22,591.89 188.00,592.00 188.00,608.00 190.22,608.44 191.00,609.00 191.56,609.78 191.89,610.78">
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
    <junction id="A2A1.120.00" type="priority" x="200.00" y="480.00" incLanes="A2A1_0 A2A1_1" intLanes=":A2A1.120.00_0_0 :A2A1.120.00_0_1 :A2A1.120.00_0_2" shape="192.00,484.00 198.40,484.00 199.23,480.97 200.77,479.03 201.36,477.79 201.60,476.00 192.00,476.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A2B2.120.00" type="priority" x="320.00" y="600.00" incLanes="A2B2_0 A2B2_1" intLanes=":A2B2.120.00_0_0 :A2B2.120.00_0_1 :A2B2.120.00_0_2" shape="324.00,601.60 324.00,592.00 316.00,592.00 316.00,598.40 319.03,599.23 320.97,600.77 322.21,601.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="400.00" y="200.00" incLanes="B1B0.120.00_0 B1B0.120.00_1 B1B0.120.00_2 C0B0.120.00_0 C0B0.120.00_1 C0B0.120.00_2 bottom1B0.120.00_0 bottom1B0.120.00_1 bottom1B0.120.00_2 A0B0.120.00_0 A0B0.120.00_1 A0B0.120.00_2" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_16_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_17_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_18_0 :B0_12_0 :B0_13_0 :B0_13_1 :B0_19_0" shape="392.00,212.00 408.00,212.00 408.44,209.78 409.00,209.00 409.78,208.44 410.78,208.11 412.00,208.00 412.00,192.00 409.78,191.56 409.00,191.00 408.44,190.22 408.11,189.22 408.00,188.00 392.00,188.00 391.56,190.22 391.00,191.00 390.22,191.56 389.22,191.89 388.00,192.00 388.00,208.00 390.22,208.44 391.00,209.00 391.56,209.78 391.89,210.78">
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
    <junction id="B0A0.120.00" type="priority" x="280.00" y="200.00" incLanes="B0A0_0 B0A0_1" intLanes=":B0A0.120.00_0_0 :B0A0.120.00_0_1 :B0A0.120.00_0_2" shape="284.00,208.00 284.00,201.60 280.97,200.77 279.03,199.23 277.79,198.64 276.00,198.40 276.00,208.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B0B1.120.00" type="priority" x="400.00" y="320.00" incLanes="B0B1_0 B0B1_1" intLanes=":B0B1.120.00_0_0 :B0B1.120.00_0_1 :B0B1.120.00_0_2" shape="398.40,324.00 408.00,324.00 408.00,316.00 401.60,316.00 400.77,319.03 399.23,320.97 398.64,322.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B0C0.120.00" type="priority" x="520.00" y="200.00" incLanes="B0C0_0 B0C0_1" intLanes=":B0C0.120.00_0_0 :B0C0.120.00_0_1 :B0C0.120.00_0_2" shape="524.00,201.60 524.00,192.00 516.00,192.00 516.00,198.40 519.03,199.23 520.97,200.77 522.21,201.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="400.00" y="400.00" incLanes="B2B1.120.00_0 B2B1.120.00_1 B2B1.120.00_2 C1B1.120.00_0 C1B1.120.00_1 C1B1.120.00_2 B0B1.120.00_0 B0B1.120.00_1 B0B1.120.00_2 A1B1.120.00_0 A1B1.120.00_1 A1B1.120.00_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_19_0" shape="392.00,412.00 408.00,412.00 408.44,409.78 409.00,409.00 409.78,408.44 410.78,408.11 412.00,408.00 412.00,392.00 409.78,391.56 409.00,391.00 408.44,390.22 408.11,389.22 408.00,388.00 392.00,388.00 391.56,390.22 391.00,391.00 390.22,391.56 389.22,391.89 388.00,392.00 388.00,408.00 390.22,408.44 391.00,409.00 391.56,409.78 391.89,410.78">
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
    <junction id="B1A1.120.00" type="priority" x="280.00" y="400.00" incLanes="B1A1_0 B1A1_1" intLanes=":B1A1.120.00_0_0 :B1A1.120.00_0_1 :B1A1.120.00_0_2" shape="284.00,408.00 284.00,401.60 280.97,400.77 279.03,399.23 277.79,398.64 276.00,398.40 276.00,408.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1B0.120.00" type="priority" x="400.00" y="280.00" incLanes="B1B0_0 B1B0_1" intLanes=":B1B0.120.00_0_0 :B1B0.120.00_0_1 :B1B0.120.00_0_2" shape="392.00,284.00 398.40,284.00 399.23,280.97 400.77,279.03 401.36,277.79 401.60,276.00 392.00,276.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1B2.120.00" type="priority" x="400.00" y="520.00" incLanes="B1B2_0 B1B2_1" intLanes=":B1B2.120.00_0_0 :B1B2.120.00_0_1 :B1B2.120.00_0_2" shape="398.40,524.00 408.00,524.00 408.00,516.00 401.60,516.00 400.77,519.03 399.23,520.97 398.64,522.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1C1.120.00" type="priority" x="520.00" y="400.00" incLanes="B1C1_0 B1C1_1" intLanes=":B1C1.120.00_0_0 :B1C1.120.00_0_1 :B1C1.120.00_0_2" shape="524.00,401.60 524.00,392.00 516.00,392.00 516.00,398.40 519.03,399.23 520.97,400.77 522.21,401.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="400.00" y="600.00" incLanes="top1B2.120.00_0 top1B2.120.00_1 top1B2.120.00_2 C2B2.120.00_0 C2B2.120.00_1 C2B2.120.00_2 B1B2.120.00_0 B1B2.120.00_1 B1B2.120.00_2 A2B2.120.00_0 A2B2.120.00_1 A2B2.120.00_2" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_17_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_18_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_19_0" shape="392.00,612.00 408.00,612.00 408.44,609.78 409.00,609.00 409.78,608.44 410.78,608.11 412.00,608.00 412.00,592.00 409.78,591.56 409.00,591.00 408.44,590.22 408.11,589.22 408.00,588.00 392.00,588.00 391.56,590.22 391.00,591.00 390.22,591.56 389.22,591.89 388.00,592.00 388.00,608.00 390.22,608.44 391.00,609.00 391.56,609.78 391.89,610.78">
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
    <junction id="B2A2.120.00" type="priority" x="280.00" y="600.00" incLanes="B2A2_0 B2A2_1" intLanes=":B2A2.120.00_0_0 :B2A2.120.00_0_1 :B2A2.120.00_0_2" shape="284.00,608.00 284.00,601.60 280.97,600.77 279.03,599.23 277.79,598.64 276.00,598.40 276.00,608.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2B1.120.00" type="priority" x="400.00" y="480.00" incLanes="B2B1_0 B2B1_1" intLanes=":B2B1.120.00_0_0 :B2B1.120.00_0_1 :B2B1.120.00_0_2" shape="392.00,484.00 398.40,484.00 399.23,480.97 400.77,479.03 401.36,477.79 401.60,476.00 392.00,476.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B2C2.120.00" type="priority" x="520.00" y="600.00" incLanes="B2C2_0 B2C2_1" intLanes=":B2C2.120.00_0_0 :B2C2.120.00_0_1 :B2C2.120.00_0_2" shape="524.00,601.60 524.00,592.00 516.00,592.00 516.00,598.40 519.03,599.23 520.97,600.77 522.21,601.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="600.00" y="200.00" incLanes="C1C0.120.00_0 C1C0.120.00_1 C1C0.120.00_2 D0C0.120.00_0 D0C0.120.00_1 D0C0.120.00_2 bottom2C0.120.00_0 bottom2C0.120.00_1 bottom2C0.120.00_2 B0C0.120.00_0 B0C0.120.00_1 B0C0.120.00_2" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_16_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_17_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_18_0 :C0_12_0 :C0_13_0 :C0_13_1 :C0_19_0" shape="592.00,212.00 608.00,212.00 608.44,209.78 609.00,209.00 609.78,208.44 610.78,208.11 612.00,208.00 612.00,192.00 609.78,191.56 609.00,191.00 608.44,190.22 608.11,189.22 608.00,188.00 592.00,188.00 591.56,190.22 591.00,191.00 590.22,191.56 589.22,191.89 588.00,192.00 588.00,208.00 590.22,208.44 591.00,209.00 591.56,209.78 591.89,210.78">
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
    <junction id="C0B0.120.00" type="priority" x="480.00" y="200.00" incLanes="C0B0_0 C0B0_1" intLanes=":C0B0.120.00_0_0 :C0B0.120.00_0_1 :C0B0.120.00_0_2" shape="484.00,208.00 484.00,201.60 480.97,200.77 479.03,199.23 477.79,198.64 476.00,198.40 476.00,208.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C0C1.120.00" type="priority" x="600.00" y="320.00" incLanes="C0C1_0 C0C1_1" intLanes=":C0C1.120.00_0_0 :C0C1.120.00_0_1 :C0C1.120.00_0_2" shape="598.40,324.00 608.00,324.00 608.00,316.00 601.60,316.00 600.77,319.03 599.23,320.97 598.64,322.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C0D0.120.00" type="priority" x="720.00" y="200.00" incLanes="C0D0_0 C0D0_1" intLanes=":C0D0.120.00_0_0 :C0D0.120.00_0_1 :C0D0.120.00_0_2" shape="724.00,201.60 724.00,192.00 716.00,192.00 716.00,198.40 719.03,199.23 720.97,200.77 722.21,201.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="600.00" y="400.00" incLanes="C2C1.120.00_0 C2C1.120.00_1 C2C1.120.00_2 D1C1.120.00_0 D1C1.120.00_1 D1C1.120.00_2 C0C1.120.00_0 C0C1.120.00_1 C0C1.120.00_2 B1C1.120.00_0 B1C1.120.00_1 B1C1.120.00_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_17_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_18_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_19_0" shape="592.00,412.00 608.00,412.00 608.44,409.78 609.00,409.00 609.78,408.44 610.78,408.11 612.00,408.00 612.00,392.00 609.78,391.56 609.00,391.00 608.44,390.22 608.11,389.22 608.00,388.00 592.00,388.00 591.56,390.22 591.00,391.00 590.22,391.56 589.22,391.89 588.00,392.00 588.00,408.00 590.22,408.44 591.00,409.00 591.56,409.78 591.89,410.78">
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
    <junction id="C1B1.120.00" type="priority" x="480.00" y="400.00" incLanes="C1B1_0 C1B1_1" intLanes=":C1B1.120.00_0_0 :C1B1.120.00_0_1 :C1B1.120.00_0_2" shape="484.00,408.00 484.00,401.60 480.97,400.77 479.03,399.23 477.79,398.64 476.00,398.40 476.00,408.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1C0.120.00" type="priority" x="600.00" y="280.00" incLanes="C1C0_0 C1C0_1" intLanes=":C1C0.120.00_0_0 :C1C0.120.00_0_1 :C1C0.120.00_0_2" shape="592.00,284.00 598.40,284.00 599.23,280.97 600.77,279.03 601.36,277.79 601.60,276.00 592.00,276.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1C2.120.00" type="priority" x="600.00" y="520.00" incLanes="C1C2_0 C1C2_1" intLanes=":C1C2.120.00_0_0 :C1C2.120.00_0_1 :C1C2.120.00_0_2" shape="598.40,524.00 608.00,524.00 608.00,516.00 601.60,516.00 600.77,519.03 599.23,520.97 598.64,522.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1D1.120.00" type="priority" x="720.00" y="400.00" incLanes="C1D1_0 C1D1_1" intLanes=":C1D1.120.00_0_0 :C1D1.120.00_0_1 :C1D1.120.00_0_2" shape="724.00,401.60 724.00,392.00 716.00,392.00 716.00,398.40 719.03,399.23 720.97,400.77 722.21,401.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="600.00" y="600.00" incLanes="top2C2.120.00_0 top2C2.120.00_1 top2C2.120.00_2 D2C2.120.00_0 D2C2.120.00_1 D2C2.120.00_2 C1C2.120.00_0 C1C2.120.00_1 C1C2.120.00_2 B2C2.120.00_0 B2C2.120.00_1 B2C2.120.00_2" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_17_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_18_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_19_0" shape="592.00,612.00 608.00,612.00 608.44,609.78 609.00,609.00 609.78,608.44 610.78,608.11 612.00,608.00 612.00,592.00 609.78,591.56 609.00,591.00 608.44,590.22 608.11,589.22 608.00,588.00 592.00,588.00 591.56,590.22 591.00,591.00 590.22,591.56 589.22,591.89 588.00,592.00 588.00,608.00 590.22,608.44 591.00,609.00 591.56,609.78 591.89,610.78">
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
    <junction id="C2B2.120.00" type="priority" x="480.00" y="600.00" incLanes="C2B2_0 C2B2_1" intLanes=":C2B2.120.00_0_0 :C2B2.120.00_0_1 :C2B2.120.00_0_2" shape="484.00,608.00 484.00,601.60 480.97,600.77 479.03,599.23 477.79,598.64 476.00,598.40 476.00,608.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2C1.120.00" type="priority" x="600.00" y="480.00" incLanes="C2C1_0 C2C1_1" intLanes=":C2C1.120.00_0_0 :C2C1.120.00_0_1 :C2C1.120.00_0_2" shape="592.00,484.00 598.40,484.00 599.23,480.97 600.77,479.03 601.36,477.79 601.60,476.00 592.00,476.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C2D2.120.00" type="priority" x="720.00" y="600.00" incLanes="C2D2_0 C2D2_1" intLanes=":C2D2.120.00_0_0 :C2D2.120.00_0_1 :C2D2.120.00_0_2" shape="724.00,601.60 724.00,592.00 716.00,592.00 716.00,598.40 719.03,599.23 720.97,600.77 722.21,601.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="800.00" y="200.00" incLanes="D1D0.120.00_0 D1D0.120.00_1 D1D0.120.00_2 E0D0.120.00_0 E0D0.120.00_1 E0D0.120.00_2 bottom3D0.120.00_0 bottom3D0.120.00_1 bottom3D0.120.00_2 C0D0.120.00_0 C0D0.120.00_1 C0D0.120.00_2" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_16_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_17_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_18_0 :D0_12_0 :D0_13_0 :D0_13_1 :D0_19_0" shape="792.00,212.00 808.00,212.00 808.44,209.78 809.00,209.00 809.78,208.44 810.78,208.11 812.00,208.00 812.00,192.00 809.78,191.56 809.00,191.00 808.44,190.22 808.11,189.22 808.00,188.00 792.00,188.00 791.56,190.22 791.00,191.00 790.22,191.56 789.22,191.89 788.00,192.00 788.00,208.00 790.22,208.44 791.00,209.00 791.56,209.78 791.89,210.78">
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
    <junction id="D0C0.120.00" type="priority" x="680.00" y="200.00" incLanes="D0C0_0 D0C0_1" intLanes=":D0C0.120.00_0_0 :D0C0.120.00_0_1 :D0C0.120.00_0_2" shape="684.00,208.00 684.00,201.60 680.97,200.77 679.03,199.23 677.79,198.64 676.00,198.40 676.00,208.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D0D1.120.00" type="priority" x="800.00" y="320.00" incLanes="D0D1_0 D0D1_1" intLanes=":D0D1.120.00_0_0 :D0D1.120.00_0_1 :D0D1.120.00_0_2" shape="798.40,324.00 808.00,324.00 808.00,316.00 801.60,316.00 800.77,319.03 799.23,320.97 798.64,322.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D0E0.120.00" type="priority" x="920.00" y="200.00" incLanes="D0E0_0 D0E0_1" intLanes=":D0E0.120.00_0_0 :D0E0.120.00_0_1 :D0E0.120.00_0_2" shape="924.00,201.60 924.00,192.00 916.00,192.00 916.00,198.40 919.03,199.23 920.97,200.77 922.21,201.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="800.00" y="400.00" incLanes="D2D1.120.00_0 D2D1.120.00_1 D2D1.120.00_2 E1D1.120.00_0 E1D1.120.00_1 E1D1.120.00_2 D0D1.120.00_0 D0D1.120.00_1 D0D1.120.00_2 C1D1.120.00_0 C1D1.120.00_1 C1D1.120.00_2" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_16_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_17_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_18_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_19_0" shape="792.00,412.00 808.00,412.00 808.44,409.78 809.00,409.00 809.78,408.44 810.78,408.11 812.00,408.00 812.00,392.00 809.78,391.56 809.00,391.00 808.44,390.22 808.11,389.22 808.00,388.00 792.00,388.00 791.56,390.22 791.00,391.00 790.22,391.56 789.22,391.89 788.00,392.00 788.00,408.00 790.22,408.44 791.00,409.00 791.56,409.78 791.89,410.78">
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
    <junction id="D1C1.120.00" type="priority" x="680.00" y="400.00" incLanes="D1C1_0 D1C1_1" intLanes=":D1C1.120.00_0_0 :D1C1.120.00_0_1 :D1C1.120.00_0_2" shape="684.00,408.00 684.00,401.60 680.97,400.77 679.03,399.23 677.79,398.64 676.00,398.40 676.00,408.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1D0.120.00" type="priority" x="800.00" y="280.00" incLanes="D1D0_0 D1D0_1" intLanes=":D1D0.120.00_0_0 :D1D0.120.00_0_1 :D1D0.120.00_0_2" shape="792.00,284.00 798.40,284.00 799.23,280.97 800.77,279.03 801.36,277.79 801.60,276.00 792.00,276.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1D2.120.00" type="priority" x="800.00" y="520.00" incLanes="D1D2_0 D1D2_1" intLanes=":D1D2.120.00_0_0 :D1D2.120.00_0_1 :D1D2.120.00_0_2" shape="798.40,524.00 808.00,524.00 808.00,516.00 801.60,516.00 800.77,519.03 799.23,520.97 798.64,522.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1E1.120.00" type="priority" x="920.00" y="400.00" incLanes="D1E1_0 D1E1_1" intLanes=":D1E1.120.00_0_0 :D1E1.120.00_0_1 :D1E1.120.00_0_2" shape="924.00,401.60 924.00,392.00 916.00,392.00 916.00,398.40 919.03,399.23 920.97,400.77 922.21,401.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D2" type="traffic_light" x="800.00" y="600.00" incLanes="top3D2.120.00_0 top3D2.120.00_1 top3D2.120.00_2 E2D2.120.00_0 E2D2.120.00_1 E2D2.120.00_2 D1D2.120.00_0 D1D2.120.00_1 D1D2.120.00_2 C2D2.120.00_0 C2D2.120.00_1 C2D2.120.00_2" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_16_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_17_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_18_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_19_0" shape="792.00,612.00 808.00,612.00 808.44,609.78 809.00,609.00 809.78,608.44 810.78,608.11 812.00,608.00 812.00,592.00 809.78,591.56 809.00,591.00 808.44,590.22 808.11,589.22 808.00,588.00 792.00,588.00 791.56,590.22 791.00,591.00 790.22,591.56 789.22,591.89 788.00,592.00 788.00,608.00 790.22,608.44 791.00,609.00 791.56,609.78 791.89,610.78">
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
    <junction id="D2C2.120.00" type="priority" x="680.00" y="600.00" incLanes="D2C2_0 D2C2_1" intLanes=":D2C2.120.00_0_0 :D2C2.120.00_0_1 :D2C2.120.00_0_2" shape="684.00,608.00 684.00,601.60 680.97,600.77 679.03,599.23 677.79,598.64 676.00,598.40 676.00,608.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D2D1.120.00" type="priority" x="800.00" y="480.00" incLanes="D2D1_0 D2D1_1" intLanes=":D2D1.120.00_0_0 :D2D1.120.00_0_1 :D2D1.120.00_0_2" shape="792.00,484.00 798.40,484.00 799.23,480.97 800.77,479.03 801.36,477.79 801.60,476.00 792.00,476.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D2E2.120.00" type="priority" x="920.00" y="600.00" incLanes="D2E2_0 D2E2_1" intLanes=":D2E2.120.00_0_0 :D2E2.120.00_0_1 :D2E2.120.00_0_2" shape="924.00,601.60 924.00,592.00 916.00,592.00 916.00,598.40 919.03,599.23 920.97,600.77 922.21,601.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E0" type="traffic_light" x="1000.00" y="200.00" incLanes="E1E0.120.00_0 E1E0.120.00_1 E1E0.120.00_2 right0E0.120.00_0 right0E0.120.00_1 right0E0.120.00_2 bottom4E0.120.00_0 bottom4E0.120.00_1 bottom4E0.120.00_2 D0E0.120.00_0 D0E0.120.00_1 D0E0.120.00_2" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_16_0 :E0_4_0 :E0_5_0 :E0_5_1 :E0_17_0 :E0_8_0 :E0_9_0 :E0_9_1 :E0_18_0 :E0_12_0 :E0_13_0 :E0_13_1 :E0_19_0" shape="992.00,212.00 1008.00,212.00 1008.44,209.78 1009.00,209.00 1009.78,208.44 1010.78,208.11 1012.00,208.00 1012.00,192.00 1009.78,191.56 1009.00,191.00 1008.44,190.22 1008.11,189.22 1008.00,188.00 992.00,188.00 991.56,190.22 991.00,191.00 990.22,191.56 989.22,191.89 988.00,192.00 988.00,208.00 990.22,208.44 991.00,209.00 991.56,209.78 991.89,210.78">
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
    <junction id="E0D0.120.00" type="priority" x="880.00" y="200.00" incLanes="E0D0_0 E0D0_1" intLanes=":E0D0.120.00_0_0 :E0D0.120.00_0_1 :E0D0.120.00_0_2" shape="884.00,208.00 884.00,201.60 880.97,200.77 879.03,199.23 877.79,198.64 876.00,198.40 876.00,208.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E0E1.120.00" type="priority" x="1000.00" y="320.00" incLanes="E0E1_0 E0E1_1" intLanes=":E0E1.120.00_0_0 :E0E1.120.00_0_1 :E0E1.120.00_0_2" shape="998.40,324.00 1008.00,324.00 1008.00,316.00 1001.60,316.00 1000.77,319.03 999.23,320.97 998.64,322.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E1" type="traffic_light" x="1000.00" y="400.00" incLanes="E2E1.120.00_0 E2E1.120.00_1 E2E1.120.00_2 right1E1.120.00_0 right1E1.120.00_1 right1E1.120.00_2 E0E1.120.00_0 E0E1.120.00_1 E0E1.120.00_2 D1E1.120.00_0 D1E1.120.00_1 D1E1.120.00_2" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_16_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_17_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_18_0 :E1_12_0 :E1_13_0 :E1_13_1 :E1_19_0" shape="992.00,412.00 1008.00,412.00 1008.44,409.78 1009.00,409.00 1009.78,408.44 1010.78,408.11 1012.00,408.00 1012.00,392.00 1009.78,391.56 1009.00,391.00 1008.44,390.22 1008.11,389.22 1008.00,388.00 992.00,388.00 991.56,390.22 991.00,391.00 990.22,391.56 989.22,391.89 988.00,392.00 988.00,408.00 990.22,408.44 991.00,409.00 991.56,409.78 991.89,410.78">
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
    <junction id="E1D1.120.00" type="priority" x="880.00" y="400.00" incLanes="E1D1_0 E1D1_1" intLanes=":E1D1.120.00_0_0 :E1D1.120.00_0_1 :E1D1.120.00_0_2" shape="884.00,408.00 884.00,401.60 880.97,400.77 879.03,399.23 877.79,398.64 876.00,398.40 876.00,408.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E1E0.120.00" type="priority" x="1000.00" y="280.00" incLanes="E1E0_0 E1E0_1" intLanes=":E1E0.120.00_0_0 :E1E0.120.00_0_1 :E1E0.120.00_0_2" shape="992.00,284.00 998.40,284.00 999.23,280.97 1000.77,279.03 1001.36,277.79 1001.60,276.00 992.00,276.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E1E2.120.00" type="priority" x="1000.00" y="520.00" incLanes="E1E2_0 E1E2_1" intLanes=":E1E2.120.00_0_0 :E1E2.120.00_0_1 :E1E2.120.00_0_2" shape="998.40,524.00 1008.00,524.00 1008.00,516.00 1001.60,516.00 1000.77,519.03 999.23,520.97 998.64,522.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E2" type="traffic_light" x="1000.00" y="600.00" incLanes="top4E2.120.00_0 top4E2.120.00_1 top4E2.120.00_2 right2E2.120.00_0 right2E2.120.00_1 right2E2.120.00_2 E1E2.120.00_0 E1E2.120.00_1 E1E2.120.00_2 D2E2.120.00_0 D2E2.120.00_1 D2E2.120.00_2" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_16_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_17_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_18_0 :E2_12_0 :E2_13_0 :E2_13_1 :E2_19_0" shape="992.00,612.00 1008.00,612.00 1008.44,609.78 1009.00,609.00 1009.78,608.44 1010.78,608.11 1012.00,608.00 1012.00,592.00 1009.78,591.56 1009.00,591.00 1008.44,590.22 1008.11,589.22 1008.00,588.00 992.00,588.00 991.56,590.22 991.00,591.00 990.22,591.56 989.22,591.89 988.00,592.00 988.00,608.00 990.22,608.44 991.00,609.00 991.56,609.78 991.89,610.78">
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
    <junction id="E2D2.120.00" type="priority" x="880.00" y="600.00" incLanes="E2D2_0 E2D2_1" intLanes=":E2D2.120.00_0_0 :E2D2.120.00_0_1 :E2D2.120.00_0_2" shape="884.00,608.00 884.00,601.60 880.97,600.77 879.03,599.23 877.79,598.64 876.00,598.40 876.00,608.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E2E1.120.00" type="priority" x="1000.00" y="480.00" incLanes="E2E1_0 E2E1_1" intLanes=":E2E1.120.00_0_0 :E2E1.120.00_0_1 :E2E1.120.00_0_2" shape="992.00,484.00 998.40,484.00 999.23,480.97 1000.77,479.03 1001.36,477.79 1001.60,476.00 992.00,476.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="200.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1" intLanes="" shape="201.60,0.00 192.00,0.00 198.40,0.00" fringe="outer"/>
    <junction id="bottom0A0.120.00" type="priority" x="200.00" y="120.00" incLanes="bottom0A0_0 bottom0A0_1" intLanes=":bottom0A0.120.00_0_0 :bottom0A0.120.00_0_1 :bottom0A0.120.00_0_2" shape="198.40,124.00 208.00,124.00 208.00,116.00 201.60,116.00 200.77,119.03 199.23,120.97 198.64,122.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom1" type="dead_end" x="400.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1" intLanes="" shape="401.60,0.00 392.00,0.00 398.40,0.00" fringe="outer"/>
    <junction id="bottom1B0.120.00" type="priority" x="400.00" y="120.00" incLanes="bottom1B0_0 bottom1B0_1" intLanes=":bottom1B0.120.00_0_0 :bottom1B0.120.00_0_1 :bottom1B0.120.00_0_2" shape="398.40,124.00 408.00,124.00 408.00,116.00 401.60,116.00 400.77,119.03 399.23,120.97 398.64,122.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom2" type="dead_end" x="600.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1" intLanes="" shape="601.60,0.00 592.00,0.00 598.40,0.00" fringe="outer"/>
    <junction id="bottom2C0.120.00" type="priority" x="600.00" y="120.00" incLanes="bottom2C0_0 bottom2C0_1" intLanes=":bottom2C0.120.00_0_0 :bottom2C0.120.00_0_1 :bottom2C0.120.00_0_2" shape="598.40,124.00 608.00,124.00 608.00,116.00 601.60,116.00 600.77,119.03 599.23,120.97 598.64,122.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom3" type="dead_end" x="800.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1" intLanes="" shape="801.60,0.00 792.00,0.00 798.40,0.00" fringe="outer"/>
    <junction id="bottom3D0.120.00" type="priority" x="800.00" y="120.00" incLanes="bottom3D0_0 bottom3D0_1" intLanes=":bottom3D0.120.00_0_0 :bottom3D0.120.00_0_1 :bottom3D0.120.00_0_2" shape="798.40,124.00 808.00,124.00 808.00,116.00 801.60,116.00 800.77,119.03 799.23,120.97 798.64,122.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom4" type="dead_end" x="1000.00" y="0.00" incLanes="E0bottom4_0 E0bottom4_1" intLanes="" shape="1001.60,0.00 992.00,0.00 998.40,0.00" fringe="outer"/>
    <junction id="bottom4E0.120.00" type="priority" x="1000.00" y="120.00" incLanes="bottom4E0_0 bottom4E0_1" intLanes=":bottom4E0.120.00_0_0 :bottom4E0.120.00_0_1 :bottom4E0.120.00_0_2" shape="998.40,124.00 1008.00,124.00 1008.00,116.00 1001.60,116.00 1000.77,119.03 999.23,120.97 998.64,122.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="left0" type="dead_end" x="0.00" y="200.00" incLanes="A0left0_0 A0left0_1" intLanes="" shape="0.00,198.40 0.00,208.00 0.00,201.60" fringe="outer"/>
    <junction id="left0A0.120.00" type="priority" x="120.00" y="200.00" incLanes="left0A0_0 left0A0_1" intLanes=":left0A0.120.00_0_0 :left0A0.120.00_0_1 :left0A0.120.00_0_2" shape="124.00,201.60 124.00,192.00 116.00,192.00 116.00,198.40 119.03,199.23 120.97,200.77 122.21,201.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="left1" type="dead_end" x="0.00" y="400.00" incLanes="A1left1_0 A1left1_1" intLanes="" shape="0.00,398.40 0.00,408.00 0.00,401.60" fringe="outer"/>
    <junction id="left1A1.120.00" type="priority" x="120.00" y="400.00" incLanes="left1A1_0 left1A1_1" intLanes=":left1A1.120.00_0_0 :left1A1.120.00_0_1 :left1A1.120.00_0_2" shape="124.00,401.60 124.00,392.00 116.00,392.00 116.00,398.40 119.03,399.23 120.97,400.77 122.21,401.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="left2" type="dead_end" x="0.00" y="600.00" incLanes="A2left2_0 A2left2_1" intLanes="" shape="0.00,598.40 0.00,608.00 0.00,601.60" fringe="outer"/>
    <junction id="left2A2.120.00" type="priority" x="120.00" y="600.00" incLanes="left2A2_0 left2A2_1" intLanes=":left2A2.120.00_0_0 :left2A2.120.00_0_1 :left2A2.120.00_0_2" shape="124.00,601.60 124.00,592.00 116.00,592.00 116.00,598.40 119.03,599.23 120.97,600.77 122.21,601.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="right0" type="dead_end" x="1200.00" y="200.00" incLanes="E0right0_0 E0right0_1" intLanes="" shape="1200.00,201.60 1200.00,192.00 1200.00,198.40" fringe="outer"/>
    <junction id="right0E0.120.00" type="priority" x="1080.00" y="200.00" incLanes="right0E0_0 right0E0_1" intLanes=":right0E0.120.00_0_0 :right0E0.120.00_0_1 :right0E0.120.00_0_2" shape="1084.00,208.00 1084.00,201.60 1080.97,200.77 1079.03,199.23 1077.79,198.64 1076.00,198.40 1076.00,208.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="right1" type="dead_end" x="1200.00" y="400.00" incLanes="E1right1_0 E1right1_1" intLanes="" shape="1200.00,401.60 1200.00,392.00 1200.00,398.40" fringe="outer"/>
    <junction id="right1E1.120.00" type="priority" x="1080.00" y="400.00" incLanes="right1E1_0 right1E1_1" intLanes=":right1E1.120.00_0_0 :right1E1.120.00_0_1 :right1E1.120.00_0_2" shape="1084.00,408.00 1084.00,401.60 1080.97,400.77 1079.03,399.23 1077.79,398.64 1076.00,398.40 1076.00,408.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="right2" type="dead_end" x="1200.00" y="600.00" incLanes="E2right2_0 E2right2_1" intLanes="" shape="1200.00,601.60 1200.00,592.00 1200.00,598.40" fringe="outer"/>
    <junction id="right2E2.120.00" type="priority" x="1080.00" y="600.00" incLanes="right2E2_0 right2E2_1" intLanes=":right2E2.120.00_0_0 :right2E2.120.00_0_1 :right2E2.120.00_0_2" shape="1084.00,608.00 1084.00,601.60 1080.97,600.77 1079.03,599.23 1077.79,598.64 1076.00,598.40 1076.00,608.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top0" type="dead_end" x="200.00" y="800.00" incLanes="A2top0_0 A2top0_1" intLanes="" shape="198.40,800.00 208.00,800.00 201.60,800.00" fringe="outer"/>
    <junction id="top0A2.120.00" type="priority" x="200.00" y="680.00" incLanes="top0A2_0 top0A2_1" intLanes=":top0A2.120.00_0_0 :top0A2.120.00_0_1 :top0A2.120.00_0_2" shape="192.00,684.00 198.40,684.00 199.23,680.97 200.77,679.03 201.36,677.79 201.60,676.00 192.00,676.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top1" type="dead_end" x="400.00" y="800.00" incLanes="B2top1_0 B2top1_1" intLanes="" shape="398.40,800.00 408.00,800.00 401.60,800.00" fringe="outer"/>
    <junction id="top1B2.120.00" type="priority" x="400.00" y="680.00" incLanes="top1B2_0 top1B2_1" intLanes=":top1B2.120.00_0_0 :top1B2.120.00_0_1 :top1B2.120.00_0_2" shape="392.00,684.00 398.40,684.00 399.23,680.97 400.77,679.03 401.36,677.79 401.60,676.00 392.00,676.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top2" type="dead_end" x="600.00" y="800.00" incLanes="C2top2_0 C2top2_1" intLanes="" shape="598.40,800.00 608.00,800.00 601.60,800.00" fringe="outer"/>
    <junction id="top2C2.120.00" type="priority" x="600.00" y="680.00" incLanes="top2C2_0 top2C2_1" intLanes=":top2C2.120.00_0_0 :top2C2.120.00_0_1 :top2C2.120.00_0_2" shape="592.00,684.00 598.40,684.00 599.23,680.97 600.77,679.03 601.36,677.79 601.60,676.00 592.00,676.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top3" type="dead_end" x="800.00" y="800.00" incLanes="D2top3_0 D2top3_1" intLanes="" shape="798.40,800.00 808.00,800.00 801.60,800.00" fringe="outer"/>
    <junction id="top3D2.120.00" type="priority" x="800.00" y="680.00" incLanes="top3D2_0 top3D2_1" intLanes=":top3D2.120.00_0_0 :top3D2.120.00_0_1 :top3D2.120.00_0_2" shape="792.00,684.00 798.40,684.00 799.23,680.97 800.77,679.03 801.36,677.79 801.60,676.00 792.00,676.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top4" type="dead_end" x="1000.00" y="800.00" incLanes="E2top4_0 E2top4_1" intLanes="" shape="998.40,800.00 1008.00,800.00 1001.60,800.00" fringe="outer"/>
    <junction id="top4E2.120.00" type="priority" x="1000.00" y="680.00" incLanes="top4E2_0 top4E2_1" intLanes=":top4E2.120.00_0_0 :top4E2.120.00_0_1 :top4E2.120.00_0_2" shape="992.00,684.00 998.40,684.00 999.23,680.97 1000.77,679.03 1001.36,677.79 1001.60,676.00 992.00,676.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>

    <junction id=":A0_16_0" type="internal" x="200.71" y="205.74" incLanes=":A0_3_0 bottom0A0.120.00_0 bottom0A0.120.00_1" intLanes=":A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A0_17_0" type="internal" x="205.74" y="199.29" incLanes=":A0_7_0 left0A0.120.00_0 left0A0.120.00_1" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_9_0 :A0_9_1 :A0_11_0 :A0_12_0 :A0_13_0 :A0_13_1"/>
    <junction id=":A0_18_0" type="internal" x="199.29" y="194.26" incLanes=":A0_11_0 A1A0.120.00_0 A1A0.120.00_1" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_5_0 :A0_5_1 :A0_7_0 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A0_19_0" type="internal" x="194.26" y="200.71" incLanes=":A0_15_0 B0A0.120.00_0 B0A0.120.00_1" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_9_0 :A0_9_1 :A0_11_0"/>
    <junction id=":A1_16_0" type="internal" x="200.71" y="405.74" incLanes=":A1_3_0 A0A1.120.00_0 A0A1.120.00_1" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_17_0" type="internal" x="205.74" y="399.29" incLanes=":A1_7_0 left1A1.120.00_0 left1A1.120.00_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1"/>
    <junction id=":A1_18_0" type="internal" x="199.29" y="394.26" incLanes=":A1_11_0 A2A1.120.00_0 A2A1.120.00_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_19_0" type="internal" x="194.26" y="400.71" incLanes=":A1_15_0 B1A1.120.00_0 B1A1.120.00_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_9_0 :A1_9_1 :A1_11_0"/>
    <junction id=":A2_16_0" type="internal" x="200.71" y="605.74" incLanes=":A2_3_0 A1A2.120.00_0 A1A2.120.00_1" intLanes=":A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A2_17_0" type="internal" x="205.74" y="599.29" incLanes=":A2_7_0 left2A2.120.00_0 left2A2.120.00_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_9_0 :A2_9_1 :A2_11_0 :A2_12_0 :A2_13_0 :A2_13_1"/>
    <junction id=":A2_18_0" type="internal" x="199.29" y="594.26" incLanes=":A2_11_0 top0A2.120.00_0 top0A2.120.00_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_5_0 :A2_5_1 :A2_7_0 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A2_19_0" type="internal" x="194.26" y="600.71" incLanes=":A2_15_0 B2A2.120.00_0 B2A2.120.00_1" intLanes=":A2_1_0 :A2_1_1 :A2_3_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_9_0 :A2_9_1 :A2_11_0"/>
    <junction id=":B0_16_0" type="internal" x="400.71" y="205.74" incLanes=":B0_3_0 bottom1B0.120.00_0 bottom1B0.120.00_1" intLanes=":B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B0_17_0" type="internal" x="405.74" y="199.29" incLanes=":B0_7_0 A0B0.120.00_0 A0B0.120.00_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_9_0 :B0_9_1 :B0_11_0 :B0_12_0 :B0_13_0 :B0_13_1"/>
    <junction id=":B0_18_0" type="internal" x="399.29" y="194.26" incLanes=":B0_11_0 B1B0.120.00_0 B1B0.120.00_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_5_0 :B0_5_1 :B0_7_0 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B0_19_0" type="internal" x="394.26" y="200.71" incLanes=":B0_15_0 C0B0.120.00_0 C0B0.120.00_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_9_0 :B0_9_1 :B0_11_0"/>
    <junction id=":B1_16_0" type="internal" x="400.71" y="405.74" incLanes=":B1_3_0 B0B1.120.00_0 B0B1.120.00_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="405.74" y="399.29" incLanes=":B1_7_0 A1B1.120.00_0 A1B1.120.00_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1"/>
    <junction id=":B1_18_0" type="internal" x="399.29" y="394.26" incLanes=":B1_11_0 B2B1.120.00_0 B2B1.120.00_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="394.26" y="400.71" incLanes=":B1_15_0 C1B1.120.00_0 C1B1.120.00_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":B2_16_0" type="internal" x="400.71" y="605.74" incLanes=":B2_3_0 B1B2.120.00_0 B1B2.120.00_1" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="405.74" y="599.29" incLanes=":B2_7_0 A2B2.120.00_0 A2B2.120.00_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_9_0 :B2_9_1 :B2_11_0 :B2_12_0 :B2_13_0 :B2_13_1"/>
    <junction id=":B2_18_0" type="internal" x="399.29" y="594.26" incLanes=":B2_11_0 top1B2.120.00_0 top1B2.120.00_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_19_0" type="internal" x="394.26" y="600.71" incLanes=":B2_15_0 C2B2.120.00_0 C2B2.120.00_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_9_0 :B2_9_1 :B2_11_0"/>
    <junction id=":C0_16_0" type="internal" x="600.71" y="205.74" incLanes=":C0_3_0 bottom2C0.120.00_0 bottom2C0.120.00_1" intLanes=":C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C0_17_0" type="internal" x="605.74" y="199.29" incLanes=":C0_7_0 B0C0.120.00_0 B0C0.120.00_1" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_9_0 :C0_9_1 :C0_11_0 :C0_12_0 :C0_13_0 :C0_13_1"/>
    <junction id=":C0_18_0" type="internal" x="599.29" y="194.26" incLanes=":C0_11_0 C1C0.120.00_0 C1C0.120.00_1" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_5_0 :C0_5_1 :C0_7_0 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C0_19_0" type="internal" x="594.26" y="200.71" incLanes=":C0_15_0 D0C0.120.00_0 D0C0.120.00_1" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_9_0 :C0_9_1 :C0_11_0"/>
    <junction id=":C1_16_0" type="internal" x="600.71" y="405.74" incLanes=":C1_3_0 C0C1.120.00_0 C0C1.120.00_1" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_17_0" type="internal" x="605.74" y="399.29" incLanes=":C1_7_0 B1C1.120.00_0 B1C1.120.00_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1"/>
    <junction id=":C1_18_0" type="internal" x="599.29" y="394.26" incLanes=":C1_11_0 C2C1.120.00_0 C2C1.120.00_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_19_0" type="internal" x="594.26" y="400.71" incLanes=":C1_15_0 D1C1.120.00_0 D1C1.120.00_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0"/>
    <junction id=":C2_16_0" type="internal" x="600.71" y="605.74" incLanes=":C2_3_0 C1C2.120.00_0 C1C2.120.00_1" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_17_0" type="internal" x="605.74" y="599.29" incLanes=":C2_7_0 B2C2.120.00_0 B2C2.120.00_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_9_0 :C2_9_1 :C2_11_0 :C2_12_0 :C2_13_0 :C2_13_1"/>
    <junction id=":C2_18_0" type="internal" x="599.29" y="594.26" incLanes=":C2_11_0 top2C2.120.00_0 top2C2.120.00_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_19_0" type="internal" x="594.26" y="600.71" incLanes=":C2_15_0 D2C2.120.00_0 D2C2.120.00_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_9_0 :C2_9_1 :C2_11_0"/>
    <junction id=":D0_16_0" type="internal" x="800.71" y="205.74" incLanes=":D0_3_0 bottom3D0.120.00_0 bottom3D0.120.00_1" intLanes=":D0_5_0 :D0_5_1 :D0_7_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D0_17_0" type="internal" x="805.74" y="199.29" incLanes=":D0_7_0 C0D0.120.00_0 C0D0.120.00_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_9_0 :D0_9_1 :D0_11_0 :D0_12_0 :D0_13_0 :D0_13_1"/>
    <junction id=":D0_18_0" type="internal" x="799.29" y="194.26" incLanes=":D0_11_0 D1D0.120.00_0 D1D0.120.00_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_5_0 :D0_5_1 :D0_7_0 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D0_19_0" type="internal" x="794.26" y="200.71" incLanes=":D0_15_0 E0D0.120.00_0 E0D0.120.00_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_9_0 :D0_9_1 :D0_11_0"/>
    <junction id=":D1_16_0" type="internal" x="800.71" y="405.74" incLanes=":D1_3_0 D0D1.120.00_0 D0D1.120.00_1" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_17_0" type="internal" x="805.74" y="399.29" incLanes=":D1_7_0 C1D1.120.00_0 C1D1.120.00_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_9_0 :D1_9_1 :D1_11_0 :D1_12_0 :D1_13_0 :D1_13_1"/>
    <junction id=":D1_18_0" type="internal" x="799.29" y="394.26" incLanes=":D1_11_0 D2D1.120.00_0 D2D1.120.00_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_19_0" type="internal" x="794.26" y="400.71" incLanes=":D1_15_0 E1D1.120.00_0 E1D1.120.00_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_9_0 :D1_9_1 :D1_11_0"/>
    <junction id=":D2_16_0" type="internal" x="800.71" y="605.74" incLanes=":D2_3_0 D1D2.120.00_0 D1D2.120.00_1" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_17_0" type="internal" x="805.74" y="599.29" incLanes=":D2_7_0 C2D2.120.00_0 C2D2.120.00_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_9_0 :D2_9_1 :D2_11_0 :D2_12_0 :D2_13_0 :D2_13_1"/>
    <junction id=":D2_18_0" type="internal" x="799.29" y="594.26" incLanes=":D2_11_0 top3D2.120.00_0 top3D2.120.00_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_19_0" type="internal" x="794.26" y="600.71" incLanes=":D2_15_0 E2D2.120.00_0 E2D2.120.00_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_9_0 :D2_9_1 :D2_11_0"/>
    <junction id=":E0_16_0" type="internal" x="1000.71" y="205.74" incLanes=":E0_3_0 bottom4E0.120.00_0 bottom4E0.120.00_1" intLanes=":E0_5_0 :E0_5_1 :E0_7_0 :E0_8_0 :E0_9_0 :E0_9_1 :E0_13_0 :E0_13_1 :E0_15_0"/>
    <junction id=":E0_17_0" type="internal" x="1005.74" y="199.29" incLanes=":E0_7_0 D0E0.120.00_0 D0E0.120.00_1" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_9_0 :E0_9_1 :E0_11_0 :E0_12_0 :E0_13_0 :E0_13_1"/>
    <junction id=":E0_18_0" type="internal" x="999.29" y="194.26" incLanes=":E0_11_0 E1E0.120.00_0 E1E0.120.00_1" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_5_0 :E0_5_1 :E0_7_0 :E0_13_0 :E0_13_1 :E0_15_0"/>
    <junction id=":E0_19_0" type="internal" x="994.26" y="200.71" incLanes=":E0_15_0 right0E0.120.00_0 right0E0.120.00_1" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_4_0 :E0_5_0 :E0_5_1 :E0_9_0 :E0_9_1 :E0_11_0"/>
    <junction id=":E1_16_0" type="internal" x="1000.71" y="405.74" incLanes=":E1_3_0 E0E1.120.00_0 E0E1.120.00_1" intLanes=":E1_5_0 :E1_5_1 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E1_17_0" type="internal" x="1005.74" y="399.29" incLanes=":E1_7_0 D1E1.120.00_0 D1E1.120.00_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_9_0 :E1_9_1 :E1_11_0 :E1_12_0 :E1_13_0 :E1_13_1"/>
    <junction id=":E1_18_0" type="internal" x="999.29" y="394.26" incLanes=":E1_11_0 E2E1.120.00_0 E2E1.120.00_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_5_0 :E1_5_1 :E1_7_0 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E1_19_0" type="internal" x="994.26" y="400.71" incLanes=":E1_15_0 right1E1.120.00_0 right1E1.120.00_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_9_0 :E1_9_1 :E1_11_0"/>
    <junction id=":E2_16_0" type="internal" x="1000.71" y="605.74" incLanes=":E2_3_0 E1E2.120.00_0 E1E2.120.00_1" intLanes=":E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_13_0 :E2_13_1 :E2_15_0"/>
    <junction id=":E2_17_0" type="internal" x="1005.74" y="599.29" incLanes=":E2_7_0 D2E2.120.00_0 D2E2.120.00_1" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_9_0 :E2_9_1 :E2_11_0 :E2_12_0 :E2_13_0 :E2_13_1"/>
    <junction id=":E2_18_0" type="internal" x="999.29" y="594.26" incLanes=":E2_11_0 top4E2.120.00_0 top4E2.120.00_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_5_0 :E2_5_1 :E2_7_0 :E2_13_0 :E2_13_1 :E2_15_0"/>
    <junction id=":E2_19_0" type="internal" x="994.26" y="600.71" incLanes=":E2_15_0 right2E2.120.00_0 right2E2.120.00_1" intLanes=":E2_1_0 :E2_1_1 :E2_3_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_9_0 :E2_9_1 :E2_11_0"/>

    <connection from="A0A1" to="A0A1.120.00" fromLane="0" toLane="0" via=":A0A1.120.00_0_0" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.120.00" fromLane="1" toLane="1" via=":A0A1.120.00_0_1" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.120.00" fromLane="1" toLane="2" via=":A0A1.120.00_0_2" dir="s" state="M"/>
    <connection from="A0A1.120.00" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="O"/>
    <connection from="A0A1.120.00" to="A1A2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="O"/>
    <connection from="A0A1.120.00" to="A1A2" fromLane="1" toLane="1" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="A0A1.120.00" to="A1left1" fromLane="2" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="A0B0" to="A0B0.120.00" fromLane="0" toLane="0" via=":A0B0.120.00_0_0" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.120.00" fromLane="1" toLane="1" via=":A0B0.120.00_0_1" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.120.00" fromLane="1" toLane="2" via=":A0B0.120.00_0_2" dir="s" state="M"/>
    <connection from="A0B0.120.00" to="B0bottom1" fromLane="0" toLane="0" via=":B0_12_0" tl="B0" linkIndex="12" dir="r" state="o"/>
    <connection from="A0B0.120.00" to="B0C0" fromLane="0" toLane="0" via=":B0_13_0" tl="B0" linkIndex="13" dir="s" state="o"/>
    <connection from="A0B0.120.00" to="B0C0" fromLane="1" toLane="1" via=":B0_13_1" tl="B0" linkIndex="14" dir="s" state="o"/>
    <connection from="A0B0.120.00" to="B0B1" fromLane="2" toLane="1" via=":B0_15_0" tl="B0" linkIndex="15" dir="l" state="o"/>
    <connection from="A1A0" to="A1A0.120.00" fromLane="0" toLane="0" via=":A1A0.120.00_0_0" dir="s" state="M"/>
    <connection from="A1A0" to="A1A0.120.00" fromLane="1" toLane="1" via=":A1A0.120.00_0_1" dir="s" state="M"/>
    <connection from="A1A0" to="A1A0.120.00" fromLane="1" toLane="2" via=":A1A0.120.00_0_2" dir="s" state="M"/>
    <connection from="A1A0.120.00" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="A1A0.120.00" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="O"/>
    <connection from="A1A0.120.00" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_1" tl="A0" linkIndex="2" dir="s" state="O"/>
    <connection from="A1A0.120.00" to="A0B0" fromLane="2" toLane="1" via=":A0_3_0" tl="A0" linkIndex="3" dir="l" state="o"/>
    <connection from="A1A2" to="A1A2.120.00" fromLane="0" toLane="0" via=":A1A2.120.00_0_0" dir="s" state="M"/>
    <connection from="A1A2" to="A1A2.120.00" fromLane="1" toLane="1" via=":A1A2.120.00_0_1" dir="s" state="M"/>
    <connection from="A1A2" to="A1A2.120.00" fromLane="1" toLane="2" via=":A1A2.120.00_0_2" dir="s" state="M"/>
    <connection from="A1A2.120.00" to="A2B2" fromLane="0" toLane="0" via=":A2_8_0" tl="A2" linkIndex="8" dir="r" state="O"/>
    <connection from="A1A2.120.00" to="A2top0" fromLane="0" toLane="0" via=":A2_9_0" tl="A2" linkIndex="9" dir="s" state="O"/>
    <connection from="A1A2.120.00" to="A2top0" fromLane="1" toLane="1" via=":A2_9_1" tl="A2" linkIndex="10" dir="s" state="O"/>
    <connection from="A1A2.120.00" to="A2left2" fromLane="2" toLane="1" via=":A2_11_0" tl="A2" linkIndex="11" dir="l" state="o"/>
    <connection from="A1B1" to="A1B1.120.00" fromLane="0" toLane="0" via=":A1B1.120.00_0_0" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.120.00" fromLane="1" toLane="1" via=":A1B1.120.00_0_1" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.120.00" fromLane="1" toLane="2" via=":A1B1.120.00_0_2" dir="s" state="M"/>
    <connection from="A1B1.120.00" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1.120.00" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1.120.00" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1.120.00" to="B1B2" fromLane="2" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="A2A1" to="A2A1.120.00" fromLane="0" toLane="0" via=":A2A1.120.00_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A2A1.120.00" fromLane="1" toLane="1" via=":A2A1.120.00_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A2A1.120.00" fromLane="1" toLane="2" via=":A2A1.120.00_0_2" dir="s" state="M"/>
    <connection from="A2A1.120.00" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="A2A1.120.00" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1.120.00" to="A1A0" fromLane="1" toLane="1" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="A2A1.120.00" to="A1B1" fromLane="2" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="A2B2" to="A2B2.120.00" fromLane="0" toLane="0" via=":A2B2.120.00_0_0" dir="s" state="M"/>
    <connection from="A2B2" to="A2B2.120.00" fromLane="1" toLane="1" via=":A2B2.120.00_0_1" dir="s" state="M"/>
    <connection from="A2B2" to="A2B2.120.00" fromLane="1" toLane="2" via=":A2B2.120.00_0_2" dir="s" state="M"/>
    <connection from="A2B2.120.00" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" tl="B2" linkIndex="12" dir="r" state="o"/>
    <connection from="A2B2.120.00" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="A2B2.120.00" to="B2C2" fromLane="1" toLane="1" via=":B2_13_1" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="A2B2.120.00" to="B2top1" fromLane="2" toLane="1" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="B0A0" to="B0A0.120.00" fromLane="0" toLane="0" via=":B0A0.120.00_0_0" dir="s" state="M"/>
    <connection from="B0A0" to="B0A0.120.00" fromLane="1" toLane="1" via=":B0A0.120.00_0_1" dir="s" state="M"/>
    <connection from="B0A0" to="B0A0.120.00" fromLane="1" toLane="2" via=":B0A0.120.00_0_2" dir="s" state="M"/>
    <connection from="B0A0.120.00" to="A0A1" fromLane="0" toLane="0" via=":A0_4_0" tl="A0" linkIndex="4" dir="r" state="o"/>
    <connection from="B0A0.120.00" to="A0left0" fromLane="0" toLane="0" via=":A0_5_0" tl="A0" linkIndex="5" dir="s" state="o"/>
    <connection from="B0A0.120.00" to="A0left0" fromLane="1" toLane="1" via=":A0_5_1" tl="A0" linkIndex="6" dir="s" state="o"/>
    <connection from="B0A0.120.00" to="A0bottom0" fromLane="2" toLane="1" via=":A0_7_0" tl="A0" linkIndex="7" dir="l" state="o"/>
    <connection from="B0B1" to="B0B1.120.00" fromLane="0" toLane="0" via=":B0B1.120.00_0_0" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.120.00" fromLane="1" toLane="1" via=":B0B1.120.00_0_1" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.120.00" fromLane="1" toLane="2" via=":B0B1.120.00_0_2" dir="s" state="M"/>
    <connection from="B0B1.120.00" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1.120.00" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1.120.00" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="B0B1.120.00" to="B1A1" fromLane="2" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="B0C0.120.00" fromLane="0" toLane="0" via=":B0C0.120.00_0_0" dir="s" state="M"/>
    <connection from="B0C0" to="B0C0.120.00" fromLane="1" toLane="1" via=":B0C0.120.00_0_1" dir="s" state="M"/>
    <connection from="B0C0" to="B0C0.120.00" fromLane="1" toLane="2" via=":B0C0.120.00_0_2" dir="s" state="M"/>
    <connection from="B0C0.120.00" to="C0bottom2" fromLane="0" toLane="0" via=":C0_12_0" tl="C0" linkIndex="12" dir="r" state="o"/>
    <connection from="B0C0.120.00" to="C0D0" fromLane="0" toLane="0" via=":C0_13_0" tl="C0" linkIndex="13" dir="s" state="o"/>
    <connection from="B0C0.120.00" to="C0D0" fromLane="1" toLane="1" via=":C0_13_1" tl="C0" linkIndex="14" dir="s" state="o"/>
    <connection from="B0C0.120.00" to="C0C1" fromLane="2" toLane="1" via=":C0_15_0" tl="C0" linkIndex="15" dir="l" state="o"/>
    <connection from="B1A1" to="B1A1.120.00" fromLane="0" toLane="0" via=":B1A1.120.00_0_0" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.120.00" fromLane="1" toLane="1" via=":B1A1.120.00_0_1" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.120.00" fromLane="1" toLane="2" via=":B1A1.120.00_0_2" dir="s" state="M"/>
    <connection from="B1A1.120.00" to="A1A2" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1.120.00" to="A1left1" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="B1A1.120.00" to="A1left1" fromLane="1" toLane="1" via=":A1_5_1" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1.120.00" to="A1A0" fromLane="2" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B0" to="B1B0.120.00" fromLane="0" toLane="0" via=":B1B0.120.00_0_0" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.120.00" fromLane="1" toLane="1" via=":B1B0.120.00_0_1" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.120.00" fromLane="1" toLane="2" via=":B1B0.120.00_0_2" dir="s" state="M"/>
    <connection from="B1B0.120.00" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="B1B0.120.00" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="O"/>
    <connection from="B1B0.120.00" to="B0bottom1" fromLane="1" toLane="1" via=":B0_1_1" tl="B0" linkIndex="2" dir="s" state="O"/>
    <connection from="B1B0.120.00" to="B0C0" fromLane="2" toLane="1" via=":B0_3_0" tl="B0" linkIndex="3" dir="l" state="o"/>
    <connection from="B1B2" to="B1B2.120.00" fromLane="0" toLane="0" via=":B1B2.120.00_0_0" dir="s" state="M"/>
    <connection from="B1B2" to="B1B2.120.00" fromLane="1" toLane="1" via=":B1B2.120.00_0_1" dir="s" state="M"/>
    <connection from="B1B2" to="B1B2.120.00" fromLane="1" toLane="2" via=":B1B2.120.00_0_2" dir="s" state="M"/>
    <connection from="B1B2.120.00" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" tl="B2" linkIndex="8" dir="r" state="O"/>
    <connection from="B1B2.120.00" to="B2top1" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="s" state="O"/>
    <connection from="B1B2.120.00" to="B2top1" fromLane="1" toLane="1" via=":B2_9_1" tl="B2" linkIndex="10" dir="s" state="O"/>
    <connection from="B1B2.120.00" to="B2A2" fromLane="2" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="B1C1" to="B1C1.120.00" fromLane="0" toLane="0" via=":B1C1.120.00_0_0" dir="s" state="M"/>
    <connection from="B1C1" to="B1C1.120.00" fromLane="1" toLane="1" via=":B1C1.120.00_0_1" dir="s" state="M"/>
    <connection from="B1C1" to="B1C1.120.00" fromLane="1" toLane="2" via=":B1C1.120.00_0_2" dir="s" state="M"/>
    <connection from="B1C1.120.00" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1.120.00" to="C1D1" fromLane="0" toLane="0" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1.120.00" to="C1D1" fromLane="1" toLane="1" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1.120.00" to="C1C2" fromLane="2" toLane="1" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="B2A2.120.00" fromLane="0" toLane="0" via=":B2A2.120.00_0_0" dir="s" state="M"/>
    <connection from="B2A2" to="B2A2.120.00" fromLane="1" toLane="1" via=":B2A2.120.00_0_1" dir="s" state="M"/>
    <connection from="B2A2" to="B2A2.120.00" fromLane="1" toLane="2" via=":B2A2.120.00_0_2" dir="s" state="M"/>
    <connection from="B2A2.120.00" to="A2top0" fromLane="0" toLane="0" via=":A2_4_0" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2.120.00" to="A2left2" fromLane="0" toLane="0" via=":A2_5_0" tl="A2" linkIndex="5" dir="s" state="o"/>
    <connection from="B2A2.120.00" to="A2left2" fromLane="1" toLane="1" via=":A2_5_1" tl="A2" linkIndex="6" dir="s" state="o"/>
    <connection from="B2A2.120.00" to="A2A1" fromLane="2" toLane="1" via=":A2_7_0" tl="A2" linkIndex="7" dir="l" state="o"/>
    <connection from="B2B1" to="B2B1.120.00" fromLane="0" toLane="0" via=":B2B1.120.00_0_0" dir="s" state="M"/>
    <connection from="B2B1" to="B2B1.120.00" fromLane="1" toLane="1" via=":B2B1.120.00_0_1" dir="s" state="M"/>
    <connection from="B2B1" to="B2B1.120.00" fromLane="1" toLane="2" via=":B2B1.120.00_0_2" dir="s" state="M"/>
    <connection from="B2B1.120.00" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1.120.00" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1.120.00" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1.120.00" to="B1C1" fromLane="2" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2C2" to="B2C2.120.00" fromLane="0" toLane="0" via=":B2C2.120.00_0_0" dir="s" state="M"/>
    <connection from="B2C2" to="B2C2.120.00" fromLane="1" toLane="1" via=":B2C2.120.00_0_1" dir="s" state="M"/>
    <connection from="B2C2" to="B2C2.120.00" fromLane="1" toLane="2" via=":B2C2.120.00_0_2" dir="s" state="M"/>
    <connection from="B2C2.120.00" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" tl="C2" linkIndex="12" dir="r" state="o"/>
    <connection from="B2C2.120.00" to="C2D2" fromLane="0" toLane="0" via=":C2_13_0" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2C2.120.00" to="C2D2" fromLane="1" toLane="1" via=":C2_13_1" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2C2.120.00" to="C2top2" fromLane="2" toLane="1" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="C0B0" to="C0B0.120.00" fromLane="0" toLane="0" via=":C0B0.120.00_0_0" dir="s" state="M"/>
    <connection from="C0B0" to="C0B0.120.00" fromLane="1" toLane="1" via=":C0B0.120.00_0_1" dir="s" state="M"/>
    <connection from="C0B0" to="C0B0.120.00" fromLane="1" toLane="2" via=":C0B0.120.00_0_2" dir="s" state="M"/>
    <connection from="C0B0.120.00" to="B0B1" fromLane="0" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="r" state="o"/>
    <connection from="C0B0.120.00" to="B0A0" fromLane="0" toLane="0" via=":B0_5_0" tl="B0" linkIndex="5" dir="s" state="o"/>
    <connection from="C0B0.120.00" to="B0A0" fromLane="1" toLane="1" via=":B0_5_1" tl="B0" linkIndex="6" dir="s" state="o"/>
    <connection from="C0B0.120.00" to="B0bottom1" fromLane="2" toLane="1" via=":B0_7_0" tl="B0" linkIndex="7" dir="l" state="o"/>
    <connection from="C0C1" to="C0C1.120.00" fromLane="0" toLane="0" via=":C0C1.120.00_0_0" dir="s" state="M"/>
    <connection from="C0C1" to="C0C1.120.00" fromLane="1" toLane="1" via=":C0C1.120.00_0_1" dir="s" state="M"/>
    <connection from="C0C1" to="C0C1.120.00" fromLane="1" toLane="2" via=":C0C1.120.00_0_2" dir="s" state="M"/>
    <connection from="C0C1.120.00" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="C0C1.120.00" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="C0C1.120.00" to="C1C2" fromLane="1" toLane="1" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="C0C1.120.00" to="C1B1" fromLane="2" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="C0D0.120.00" fromLane="0" toLane="0" via=":C0D0.120.00_0_0" dir="s" state="M"/>
    <connection from="C0D0" to="C0D0.120.00" fromLane="1" toLane="1" via=":C0D0.120.00_0_1" dir="s" state="M"/>
    <connection from="C0D0" to="C0D0.120.00" fromLane="1" toLane="2" via=":C0D0.120.00_0_2" dir="s" state="M"/>
    <connection from="C0D0.120.00" to="D0bottom3" fromLane="0" toLane="0" via=":D0_12_0" tl="D0" linkIndex="12" dir="r" state="o"/>
    <connection from="C0D0.120.00" to="D0E0" fromLane="0" toLane="0" via=":D0_13_0" tl="D0" linkIndex="13" dir="s" state="o"/>
    <connection from="C0D0.120.00" to="D0E0" fromLane="1" toLane="1" via=":D0_13_1" tl="D0" linkIndex="14" dir="s" state="o"/>
    <connection from="C0D0.120.00" to="D0D1" fromLane="2" toLane="1" via=":D0_15_0" tl="D0" linkIndex="15" dir="l" state="o"/>
    <connection from="C1B1" to="C1B1.120.00" fromLane="0" toLane="0" via=":C1B1.120.00_0_0" dir="s" state="M"/>
    <connection from="C1B1" to="C1B1.120.00" fromLane="1" toLane="1" via=":C1B1.120.00_0_1" dir="s" state="M"/>
    <connection from="C1B1" to="C1B1.120.00" fromLane="1" toLane="2" via=":C1B1.120.00_0_2" dir="s" state="M"/>
    <connection from="C1B1.120.00" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1.120.00" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1.120.00" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1.120.00" to="B1B0" fromLane="2" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C1C0.120.00" fromLane="0" toLane="0" via=":C1C0.120.00_0_0" dir="s" state="M"/>
    <connection from="C1C0" to="C1C0.120.00" fromLane="1" toLane="1" via=":C1C0.120.00_0_1" dir="s" state="M"/>
    <connection from="C1C0" to="C1C0.120.00" fromLane="1" toLane="2" via=":C1C0.120.00_0_2" dir="s" state="M"/>
    <connection from="C1C0.120.00" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="O"/>
    <connection from="C1C0.120.00" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="O"/>
    <connection from="C1C0.120.00" to="C0bottom2" fromLane="1" toLane="1" via=":C0_1_1" tl="C0" linkIndex="2" dir="s" state="O"/>
    <connection from="C1C0.120.00" to="C0D0" fromLane="2" toLane="1" via=":C0_3_0" tl="C0" linkIndex="3" dir="l" state="o"/>
    <connection from="C1C2" to="C1C2.120.00" fromLane="0" toLane="0" via=":C1C2.120.00_0_0" dir="s" state="M"/>
    <connection from="C1C2" to="C1C2.120.00" fromLane="1" toLane="1" via=":C1C2.120.00_0_1" dir="s" state="M"/>
    <connection from="C1C2" to="C1C2.120.00" fromLane="1" toLane="2" via=":C1C2.120.00_0_2" dir="s" state="M"/>
    <connection from="C1C2.120.00" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="r" state="O"/>
    <connection from="C1C2.120.00" to="C2top2" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="C1C2.120.00" to="C2top2" fromLane="1" toLane="1" via=":C2_9_1" tl="C2" linkIndex="10" dir="s" state="O"/>
    <connection from="C1C2.120.00" to="C2B2" fromLane="2" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="C1D1" to="C1D1.120.00" fromLane="0" toLane="0" via=":C1D1.120.00_0_0" dir="s" state="M"/>
    <connection from="C1D1" to="C1D1.120.00" fromLane="1" toLane="1" via=":C1D1.120.00_0_1" dir="s" state="M"/>
    <connection from="C1D1" to="C1D1.120.00" fromLane="1" toLane="2" via=":C1D1.120.00_0_2" dir="s" state="M"/>
    <connection from="C1D1.120.00" to="D1D0" fromLane="0" toLane="0" via=":D1_12_0" tl="D1" linkIndex="12" dir="r" state="o"/>
    <connection from="C1D1.120.00" to="D1E1" fromLane="0" toLane="0" via=":D1_13_0" tl="D1" linkIndex="13" dir="s" state="o"/>
    <connection from="C1D1.120.00" to="D1E1" fromLane="1" toLane="1" via=":D1_13_1" tl="D1" linkIndex="14" dir="s" state="o"/>
    <connection from="C1D1.120.00" to="D1D2" fromLane="2" toLane="1" via=":D1_15_0" tl="D1" linkIndex="15" dir="l" state="o"/>
    <connection from="C2B2" to="C2B2.120.00" fromLane="0" toLane="0" via=":C2B2.120.00_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="C2B2.120.00" fromLane="1" toLane="1" via=":C2B2.120.00_0_1" dir="s" state="M"/>
    <connection from="C2B2" to="C2B2.120.00" fromLane="1" toLane="2" via=":C2B2.120.00_0_2" dir="s" state="M"/>
    <connection from="C2B2.120.00" to="B2top1" fromLane="0" toLane="0" via=":B2_4_0" tl="B2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2B2.120.00" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="s" state="o"/>
    <connection from="C2B2.120.00" to="B2A2" fromLane="1" toLane="1" via=":B2_5_1" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2.120.00" to="B2B1" fromLane="2" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C2C1.120.00" fromLane="0" toLane="0" via=":C2C1.120.00_0_0" dir="s" state="M"/>
    <connection from="C2C1" to="C2C1.120.00" fromLane="1" toLane="1" via=":C2C1.120.00_0_1" dir="s" state="M"/>
    <connection from="C2C1" to="C2C1.120.00" fromLane="1" toLane="2" via=":C2C1.120.00_0_2" dir="s" state="M"/>
    <connection from="C2C1.120.00" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1.120.00" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1.120.00" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2C1.120.00" to="C1D1" fromLane="2" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2D2" to="C2D2.120.00" fromLane="0" toLane="0" via=":C2D2.120.00_0_0" dir="s" state="M"/>
    <connection from="C2D2" to="C2D2.120.00" fromLane="1" toLane="1" via=":C2D2.120.00_0_1" dir="s" state="M"/>
    <connection from="C2D2" to="C2D2.120.00" fromLane="1" toLane="2" via=":C2D2.120.00_0_2" dir="s" state="M"/>
    <connection from="C2D2.120.00" to="D2D1" fromLane="0" toLane="0" via=":D2_12_0" tl="D2" linkIndex="12" dir="r" state="o"/>
    <connection from="C2D2.120.00" to="D2E2" fromLane="0" toLane="0" via=":D2_13_0" tl="D2" linkIndex="13" dir="s" state="o"/>
    <connection from="C2D2.120.00" to="D2E2" fromLane="1" toLane="1" via=":D2_13_1" tl="D2" linkIndex="14" dir="s" state="o"/>
    <connection from="C2D2.120.00" to="D2top3" fromLane="2" toLane="1" via=":D2_15_0" tl="D2" linkIndex="15" dir="l" state="o"/>
    <connection from="D0C0" to="D0C0.120.00" fromLane="0" toLane="0" via=":D0C0.120.00_0_0" dir="s" state="M"/>
    <connection from="D0C0" to="D0C0.120.00" fromLane="1" toLane="1" via=":D0C0.120.00_0_1" dir="s" state="M"/>
    <connection from="D0C0" to="D0C0.120.00" fromLane="1" toLane="2" via=":D0C0.120.00_0_2" dir="s" state="M"/>
    <connection from="D0C0.120.00" to="C0C1" fromLane="0" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="r" state="o"/>
    <connection from="D0C0.120.00" to="C0B0" fromLane="0" toLane="0" via=":C0_5_0" tl="C0" linkIndex="5" dir="s" state="o"/>
    <connection from="D0C0.120.00" to="C0B0" fromLane="1" toLane="1" via=":C0_5_1" tl="C0" linkIndex="6" dir="s" state="o"/>
    <connection from="D0C0.120.00" to="C0bottom2" fromLane="2" toLane="1" via=":C0_7_0" tl="C0" linkIndex="7" dir="l" state="o"/>
    <connection from="D0D1" to="D0D1.120.00" fromLane="0" toLane="0" via=":D0D1.120.00_0_0" dir="s" state="M"/>
    <connection from="D0D1" to="D0D1.120.00" fromLane="1" toLane="1" via=":D0D1.120.00_0_1" dir="s" state="M"/>
    <connection from="D0D1" to="D0D1.120.00" fromLane="1" toLane="2" via=":D0D1.120.00_0_2" dir="s" state="M"/>
    <connection from="D0D1.120.00" to="D1E1" fromLane="0" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="r" state="O"/>
    <connection from="D0D1.120.00" to="D1D2" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="s" state="O"/>
    <connection from="D0D1.120.00" to="D1D2" fromLane="1" toLane="1" via=":D1_9_1" tl="D1" linkIndex="10" dir="s" state="O"/>
    <connection from="D0D1.120.00" to="D1C1" fromLane="2" toLane="1" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="D0E0" to="D0E0.120.00" fromLane="0" toLane="0" via=":D0E0.120.00_0_0" dir="s" state="M"/>
    <connection from="D0E0" to="D0E0.120.00" fromLane="1" toLane="1" via=":D0E0.120.00_0_1" dir="s" state="M"/>
    <connection from="D0E0" to="D0E0.120.00" fromLane="1" toLane="2" via=":D0E0.120.00_0_2" dir="s" state="M"/>
    <connection from="D0E0.120.00" to="E0bottom4" fromLane="0" toLane="0" via=":E0_12_0" tl="E0" linkIndex="12" dir="r" state="o"/>
    <connection from="D0E0.120.00" to="E0right0" fromLane="0" toLane="0" via=":E0_13_0" tl="E0" linkIndex="13" dir="s" state="o"/>
    <connection from="D0E0.120.00" to="E0right0" fromLane="1" toLane="1" via=":E0_13_1" tl="E0" linkIndex="14" dir="s" state="o"/>
    <connection from="D0E0.120.00" to="E0E1" fromLane="2" toLane="1" via=":E0_15_0" tl="E0" linkIndex="15" dir="l" state="o"/>
    <connection from="D1C1" to="D1C1.120.00" fromLane="0" toLane="0" via=":D1C1.120.00_0_0" dir="s" state="M"/>
    <connection from="D1C1" to="D1C1.120.00" fromLane="1" toLane="1" via=":D1C1.120.00_0_1" dir="s" state="M"/>
    <connection from="D1C1" to="D1C1.120.00" fromLane="1" toLane="2" via=":D1C1.120.00_0_2" dir="s" state="M"/>
    <connection from="D1C1.120.00" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1.120.00" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1.120.00" to="C1B1" fromLane="1" toLane="1" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1.120.00" to="C1C0" fromLane="2" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D1D0.120.00" fromLane="0" toLane="0" via=":D1D0.120.00_0_0" dir="s" state="M"/>
    <connection from="D1D0" to="D1D0.120.00" fromLane="1" toLane="1" via=":D1D0.120.00_0_1" dir="s" state="M"/>
    <connection from="D1D0" to="D1D0.120.00" fromLane="1" toLane="2" via=":D1D0.120.00_0_2" dir="s" state="M"/>
    <connection from="D1D0.120.00" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="O"/>
    <connection from="D1D0.120.00" to="D0bottom3" fromLane="0" toLane="0" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="O"/>
    <connection from="D1D0.120.00" to="D0bottom3" fromLane="1" toLane="1" via=":D0_1_1" tl="D0" linkIndex="2" dir="s" state="O"/>
    <connection from="D1D0.120.00" to="D0E0" fromLane="2" toLane="1" via=":D0_3_0" tl="D0" linkIndex="3" dir="l" state="o"/>
    <connection from="D1D2" to="D1D2.120.00" fromLane="0" toLane="0" via=":D1D2.120.00_0_0" dir="s" state="M"/>
    <connection from="D1D2" to="D1D2.120.00" fromLane="1" toLane="1" via=":D1D2.120.00_0_1" dir="s" state="M"/>
    <connection from="D1D2" to="D1D2.120.00" fromLane="1" toLane="2" via=":D1D2.120.00_0_2" dir="s" state="M"/>
    <connection from="D1D2.120.00" to="D2E2" fromLane="0" toLane="0" via=":D2_8_0" tl="D2" linkIndex="8" dir="r" state="O"/>
    <connection from="D1D2.120.00" to="D2top3" fromLane="0" toLane="0" via=":D2_9_0" tl="D2" linkIndex="9" dir="s" state="O"/>
    <connection from="D1D2.120.00" to="D2top3" fromLane="1" toLane="1" via=":D2_9_1" tl="D2" linkIndex="10" dir="s" state="O"/>
    <connection from="D1D2.120.00" to="D2C2" fromLane="2" toLane="1" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="D1E1" to="D1E1.120.00" fromLane="0" toLane="0" via=":D1E1.120.00_0_0" dir="s" state="M"/>
    <connection from="D1E1" to="D1E1.120.00" fromLane="1" toLane="1" via=":D1E1.120.00_0_1" dir="s" state="M"/>
    <connection from="D1E1" to="D1E1.120.00" fromLane="1" toLane="2" via=":D1E1.120.00_0_2" dir="s" state="M"/>
    <connection from="D1E1.120.00" to="E1E0" fromLane="0" toLane="0" via=":E1_12_0" tl="E1" linkIndex="12" dir="r" state="o"/>
    <connection from="D1E1.120.00" to="E1right1" fromLane="0" toLane="0" via=":E1_13_0" tl="E1" linkIndex="13" dir="s" state="o"/>
    <connection from="D1E1.120.00" to="E1right1" fromLane="1" toLane="1" via=":E1_13_1" tl="E1" linkIndex="14" dir="s" state="o"/>
    <connection from="D1E1.120.00" to="E1E2" fromLane="2" toLane="1" via=":E1_15_0" tl="E1" linkIndex="15" dir="l" state="o"/>
    <connection from="D2C2" to="D2C2.120.00" fromLane="0" toLane="0" via=":D2C2.120.00_0_0" dir="s" state="M"/>
    <connection from="D2C2" to="D2C2.120.00" fromLane="1" toLane="1" via=":D2C2.120.00_0_1" dir="s" state="M"/>
    <connection from="D2C2" to="D2C2.120.00" fromLane="1" toLane="2" via=":D2C2.120.00_0_2" dir="s" state="M"/>
    <connection from="D2C2.120.00" to="C2top2" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2C2.120.00" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="s" state="o"/>
    <connection from="D2C2.120.00" to="C2B2" fromLane="1" toLane="1" via=":C2_5_1" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2.120.00" to="C2C1" fromLane="2" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="D2D1" to="D2D1.120.00" fromLane="0" toLane="0" via=":D2D1.120.00_0_0" dir="s" state="M"/>
    <connection from="D2D1" to="D2D1.120.00" fromLane="1" toLane="1" via=":D2D1.120.00_0_1" dir="s" state="M"/>
    <connection from="D2D1" to="D2D1.120.00" fromLane="1" toLane="2" via=":D2D1.120.00_0_2" dir="s" state="M"/>
    <connection from="D2D1.120.00" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1.120.00" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1.120.00" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="D2D1.120.00" to="D1E1" fromLane="2" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2E2" to="D2E2.120.00" fromLane="0" toLane="0" via=":D2E2.120.00_0_0" dir="s" state="M"/>
    <connection from="D2E2" to="D2E2.120.00" fromLane="1" toLane="1" via=":D2E2.120.00_0_1" dir="s" state="M"/>
    <connection from="D2E2" to="D2E2.120.00" fromLane="1" toLane="2" via=":D2E2.120.00_0_2" dir="s" state="M"/>
    <connection from="D2E2.120.00" to="E2E1" fromLane="0" toLane="0" via=":E2_12_0" tl="E2" linkIndex="12" dir="r" state="o"/>
    <connection from="D2E2.120.00" to="E2right2" fromLane="0" toLane="0" via=":E2_13_0" tl="E2" linkIndex="13" dir="s" state="o"/>
    <connection from="D2E2.120.00" to="E2right2" fromLane="1" toLane="1" via=":E2_13_1" tl="E2" linkIndex="14" dir="s" state="o"/>
    <connection from="D2E2.120.00" to="E2top4" fromLane="2" toLane="1" via=":E2_15_0" tl="E2" linkIndex="15" dir="l" state="o"/>
    <connection from="E0D0" to="E0D0.120.00" fromLane="0" toLane="0" via=":E0D0.120.00_0_0" dir="s" state="M"/>
    <connection from="E0D0" to="E0D0.120.00" fromLane="1" toLane="1" via=":E0D0.120.00_0_1" dir="s" state="M"/>
    <connection from="E0D0" to="E0D0.120.00" fromLane="1" toLane="2" via=":E0D0.120.00_0_2" dir="s" state="M"/>
    <connection from="E0D0.120.00" to="D0D1" fromLane="0" toLane="0" via=":D0_4_0" tl="D0" linkIndex="4" dir="r" state="o"/>
    <connection from="E0D0.120.00" to="D0C0" fromLane="0" toLane="0" via=":D0_5_0" tl="D0" linkIndex="5" dir="s" state="o"/>
    <connection from="E0D0.120.00" to="D0C0" fromLane="1" toLane="1" via=":D0_5_1" tl="D0" linkIndex="6" dir="s" state="o"/>
    <connection from="E0D0.120.00" to="D0bottom3" fromLane="2" toLane="1" via=":D0_7_0" tl="D0" linkIndex="7" dir="l" state="o"/>
    <connection from="E0E1" to="E0E1.120.00" fromLane="0" toLane="0" via=":E0E1.120.00_0_0" dir="s" state="M"/>
    <connection from="E0E1" to="E0E1.120.00" fromLane="1" toLane="1" via=":E0E1.120.00_0_1" dir="s" state="M"/>
    <connection from="E0E1" to="E0E1.120.00" fromLane="1" toLane="2" via=":E0E1.120.00_0_2" dir="s" state="M"/>
    <connection from="E0E1.120.00" to="E1right1" fromLane="0" toLane="0" via=":E1_8_0" tl="E1" linkIndex="8" dir="r" state="O"/>
    <connection from="E0E1.120.00" to="E1E2" fromLane="0" toLane="0" via=":E1_9_0" tl="E1" linkIndex="9" dir="s" state="O"/>
    <connection from="E0E1.120.00" to="E1E2" fromLane="1" toLane="1" via=":E1_9_1" tl="E1" linkIndex="10" dir="s" state="O"/>
    <connection from="E0E1.120.00" to="E1D1" fromLane="2" toLane="1" via=":E1_11_0" tl="E1" linkIndex="11" dir="l" state="o"/>
    <connection from="E1D1" to="E1D1.120.00" fromLane="0" toLane="0" via=":E1D1.120.00_0_0" dir="s" state="M"/>
    <connection from="E1D1" to="E1D1.120.00" fromLane="1" toLane="1" via=":E1D1.120.00_0_1" dir="s" state="M"/>
    <connection from="E1D1" to="E1D1.120.00" fromLane="1" toLane="2" via=":E1D1.120.00_0_2" dir="s" state="M"/>
    <connection from="E1D1.120.00" to="D1D2" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="E1D1.120.00" to="D1C1" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="E1D1.120.00" to="D1C1" fromLane="1" toLane="1" via=":D1_5_1" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="E1D1.120.00" to="D1D0" fromLane="2" toLane="1" via=":D1_7_0" tl="D1" linkIndex="7" dir="l" state="o"/>
    <connection from="E1E0" to="E1E0.120.00" fromLane="0" toLane="0" via=":E1E0.120.00_0_0" dir="s" state="M"/>
    <connection from="E1E0" to="E1E0.120.00" fromLane="1" toLane="1" via=":E1E0.120.00_0_1" dir="s" state="M"/>
    <connection from="E1E0" to="E1E0.120.00" fromLane="1" toLane="2" via=":E1E0.120.00_0_2" dir="s" state="M"/>
    <connection from="E1E0.120.00" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="O"/>
    <connection from="E1E0.120.00" to="E0bottom4" fromLane="0" toLane="0" via=":E0_1_0" tl="E0" linkIndex="1" dir="s" state="O"/>
    <connection from="E1E0.120.00" to="E0bottom4" fromLane="1" toLane="1" via=":E0_1_1" tl="E0" linkIndex="2" dir="s" state="O"/>
    <connection from="E1E0.120.00" to="E0right0" fromLane="2" toLane="1" via=":E0_3_0" tl="E0" linkIndex="3" dir="l" state="o"/>
    <connection from="E1E2" to="E1E2.120.00" fromLane="0" toLane="0" via=":E1E2.120.00_0_0" dir="s" state="M"/>
    <connection from="E1E2" to="E1E2.120.00" fromLane="1" toLane="1" via=":E1E2.120.00_0_1" dir="s" state="M"/>
    <connection from="E1E2" to="E1E2.120.00" fromLane="1" toLane="2" via=":E1E2.120.00_0_2" dir="s" state="M"/>
    <connection from="E1E2.120.00" to="E2right2" fromLane="0" toLane="0" via=":E2_8_0" tl="E2" linkIndex="8" dir="r" state="O"/>
    <connection from="E1E2.120.00" to="E2top4" fromLane="0" toLane="0" via=":E2_9_0" tl="E2" linkIndex="9" dir="s" state="O"/>
    <connection from="E1E2.120.00" to="E2top4" fromLane="1" toLane="1" via=":E2_9_1" tl="E2" linkIndex="10" dir="s" state="O"/>
    <connection from="E1E2.120.00" to="E2D2" fromLane="2" toLane="1" via=":E2_11_0" tl="E2" linkIndex="11" dir="l" state="o"/>
    <connection from="E2D2" to="E2D2.120.00" fromLane="0" toLane="0" via=":E2D2.120.00_0_0" dir="s" state="M"/>
    <connection from="E2D2" to="E2D2.120.00" fromLane="1" toLane="1" via=":E2D2.120.00_0_1" dir="s" state="M"/>
    <connection from="E2D2" to="E2D2.120.00" fromLane="1" toLane="2" via=":E2D2.120.00_0_2" dir="s" state="M"/>
    <connection from="E2D2.120.00" to="D2top3" fromLane="0" toLane="0" via=":D2_4_0" tl="D2" linkIndex="4" dir="r" state="o"/>
    <connection from="E2D2.120.00" to="D2C2" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="s" state="o"/>
    <connection from="E2D2.120.00" to="D2C2" fromLane="1" toLane="1" via=":D2_5_1" tl="D2" linkIndex="6" dir="s" state="o"/>
    <connection from="E2D2.120.00" to="D2D1" fromLane="2" toLane="1" via=":D2_7_0" tl="D2" linkIndex="7" dir="l" state="o"/>
    <connection from="E2E1" to="E2E1.120.00" fromLane="0" toLane="0" via=":E2E1.120.00_0_0" dir="s" state="M"/>
    <connection from="E2E1" to="E2E1.120.00" fromLane="1" toLane="1" via=":E2E1.120.00_0_1" dir="s" state="M"/>
    <connection from="E2E1" to="E2E1.120.00" fromLane="1" toLane="2" via=":E2E1.120.00_0_2" dir="s" state="M"/>
    <connection from="E2E1.120.00" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="O"/>
    <connection from="E2E1.120.00" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="O"/>
    <connection from="E2E1.120.00" to="E1E0" fromLane="1" toLane="1" via=":E1_1_1" tl="E1" linkIndex="2" dir="s" state="O"/>
    <connection from="E2E1.120.00" to="E1right1" fromLane="2" toLane="1" via=":E1_3_0" tl="E1" linkIndex="3" dir="l" state="o"/>
    <connection from="bottom0A0" to="bottom0A0.120.00" fromLane="0" toLane="0" via=":bottom0A0.120.00_0_0" dir="s" state="M"/>
    <connection from="bottom0A0" to="bottom0A0.120.00" fromLane="1" toLane="1" via=":bottom0A0.120.00_0_1" dir="s" state="M"/>
    <connection from="bottom0A0" to="bottom0A0.120.00" fromLane="1" toLane="2" via=":bottom0A0.120.00_0_2" dir="s" state="M"/>
    <connection from="bottom0A0.120.00" to="A0B0" fromLane="0" toLane="0" via=":A0_8_0" tl="A0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom0A0.120.00" to="A0A1" fromLane="0" toLane="0" via=":A0_9_0" tl="A0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom0A0.120.00" to="A0A1" fromLane="1" toLane="1" via=":A0_9_1" tl="A0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom0A0.120.00" to="A0left0" fromLane="2" toLane="1" via=":A0_11_0" tl="A0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom1B0" to="bottom1B0.120.00" fromLane="0" toLane="0" via=":bottom1B0.120.00_0_0" dir="s" state="M"/>
    <connection from="bottom1B0" to="bottom1B0.120.00" fromLane="1" toLane="1" via=":bottom1B0.120.00_0_1" dir="s" state="M"/>
    <connection from="bottom1B0" to="bottom1B0.120.00" fromLane="1" toLane="2" via=":bottom1B0.120.00_0_2" dir="s" state="M"/>
    <connection from="bottom1B0.120.00" to="B0C0" fromLane="0" toLane="0" via=":B0_8_0" tl="B0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom1B0.120.00" to="B0B1" fromLane="0" toLane="0" via=":B0_9_0" tl="B0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom1B0.120.00" to="B0B1" fromLane="1" toLane="1" via=":B0_9_1" tl="B0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom1B0.120.00" to="B0A0" fromLane="2" toLane="1" via=":B0_11_0" tl="B0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom2C0" to="bottom2C0.120.00" fromLane="0" toLane="0" via=":bottom2C0.120.00_0_0" dir="s" state="M"/>
    <connection from="bottom2C0" to="bottom2C0.120.00" fromLane="1" toLane="1" via=":bottom2C0.120.00_0_1" dir="s" state="M"/>
    <connection from="bottom2C0" to="bottom2C0.120.00" fromLane="1" toLane="2" via=":bottom2C0.120.00_0_2" dir="s" state="M"/>
    <connection from="bottom2C0.120.00" to="C0D0" fromLane="0" toLane="0" via=":C0_8_0" tl="C0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom2C0.120.00" to="C0C1" fromLane="0" toLane="0" via=":C0_9_0" tl="C0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom2C0.120.00" to="C0C1" fromLane="1" toLane="1" via=":C0_9_1" tl="C0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom2C0.120.00" to="C0B0" fromLane="2" toLane="1" via=":C0_11_0" tl="C0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom3D0" to="bottom3D0.120.00" fromLane="0" toLane="0" via=":bottom3D0.120.00_0_0" dir="s" state="M"/>
    <connection from="bottom3D0" to="bottom3D0.120.00" fromLane="1" toLane="1" via=":bottom3D0.120.00_0_1" dir="s" state="M"/>
    <connection from="bottom3D0" to="bottom3D0.120.00" fromLane="1" toLane="2" via=":bottom3D0.120.00_0_2" dir="s" state="M"/>
    <connection from="bottom3D0.120.00" to="D0E0" fromLane="0" toLane="0" via=":D0_8_0" tl="D0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom3D0.120.00" to="D0D1" fromLane="0" toLane="0" via=":D0_9_0" tl="D0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom3D0.120.00" to="D0D1" fromLane="1" toLane="1" via=":D0_9_1" tl="D0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom3D0.120.00" to="D0C0" fromLane="2" toLane="1" via=":D0_11_0" tl="D0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom4E0" to="bottom4E0.120.00" fromLane="0" toLane="0" via=":bottom4E0.120.00_0_0" dir="s" state="M"/>
    <connection from="bottom4E0" to="bottom4E0.120.00" fromLane="1" toLane="1" via=":bottom4E0.120.00_0_1" dir="s" state="M"/>
    <connection from="bottom4E0" to="bottom4E0.120.00" fromLane="1" toLane="2" via=":bottom4E0.120.00_0_2" dir="s" state="M"/>
    <connection from="bottom4E0.120.00" to="E0right0" fromLane="0" toLane="0" via=":E0_8_0" tl="E0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom4E0.120.00" to="E0E1" fromLane="0" toLane="0" via=":E0_9_0" tl="E0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom4E0.120.00" to="E0E1" fromLane="1" toLane="1" via=":E0_9_1" tl="E0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom4E0.120.00" to="E0D0" fromLane="2" toLane="1" via=":E0_11_0" tl="E0" linkIndex="11" dir="l" state="o"/>
    <connection from="left0A0" to="left0A0.120.00" fromLane="0" toLane="0" via=":left0A0.120.00_0_0" dir="s" state="M"/>
    <connection from="left0A0" to="left0A0.120.00" fromLane="1" toLane="1" via=":left0A0.120.00_0_1" dir="s" state="M"/>
    <connection from="left0A0" to="left0A0.120.00" fromLane="1" toLane="2" via=":left0A0.120.00_0_2" dir="s" state="M"/>
    <connection from="left0A0.120.00" to="A0bottom0" fromLane="0" toLane="0" via=":A0_12_0" tl="A0" linkIndex="12" dir="r" state="o"/>
    <connection from="left0A0.120.00" to="A0B0" fromLane="0" toLane="0" via=":A0_13_0" tl="A0" linkIndex="13" dir="s" state="o"/>
    <connection from="left0A0.120.00" to="A0B0" fromLane="1" toLane="1" via=":A0_13_1" tl="A0" linkIndex="14" dir="s" state="o"/>
    <connection from="left0A0.120.00" to="A0A1" fromLane="2" toLane="1" via=":A0_15_0" tl="A0" linkIndex="15" dir="l" state="o"/>
    <connection from="left1A1" to="left1A1.120.00" fromLane="0" toLane="0" via=":left1A1.120.00_0_0" dir="s" state="M"/>
    <connection from="left1A1" to="left1A1.120.00" fromLane="1" toLane="1" via=":left1A1.120.00_0_1" dir="s" state="M"/>
    <connection from="left1A1" to="left1A1.120.00" fromLane="1" toLane="2" via=":left1A1.120.00_0_2" dir="s" state="M"/>
    <connection from="left1A1.120.00" to="A1A0" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="left1A1.120.00" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="left1A1.120.00" to="A1B1" fromLane="1" toLane="1" via=":A1_13_1" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="left1A1.120.00" to="A1A2" fromLane="2" toLane="1" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="left2A2" to="left2A2.120.00" fromLane="0" toLane="0" via=":left2A2.120.00_0_0" dir="s" state="M"/>
    <connection from="left2A2" to="left2A2.120.00" fromLane="1" toLane="1" via=":left2A2.120.00_0_1" dir="s" state="M"/>
    <connection from="left2A2" to="left2A2.120.00" fromLane="1" toLane="2" via=":left2A2.120.00_0_2" dir="s" state="M"/>
    <connection from="left2A2.120.00" to="A2A1" fromLane="0" toLane="0" via=":A2_12_0" tl="A2" linkIndex="12" dir="r" state="o"/>
    <connection from="left2A2.120.00" to="A2B2" fromLane="0" toLane="0" via=":A2_13_0" tl="A2" linkIndex="13" dir="s" state="o"/>
    <connection from="left2A2.120.00" to="A2B2" fromLane="1" toLane="1" via=":A2_13_1" tl="A2" linkIndex="14" dir="s" state="o"/>
    <connection from="left2A2.120.00" to="A2top0" fromLane="2" toLane="1" via=":A2_15_0" tl="A2" linkIndex="15" dir="l" state="o"/>
    <connection from="right0E0" to="right0E0.120.00" fromLane="0" toLane="0" via=":right0E0.120.00_0_0" dir="s" state="M"/>
    <connection from="right0E0" to="right0E0.120.00" fromLane="1" toLane="1" via=":right0E0.120.00_0_1" dir="s" state="M"/>
    <connection from="right0E0" to="right0E0.120.00" fromLane="1" toLane="2" via=":right0E0.120.00_0_2" dir="s" state="M"/>
    <connection from="right0E0.120.00" to="E0E1" fromLane="0" toLane="0" via=":E0_4_0" tl="E0" linkIndex="4" dir="r" state="o"/>
    <connection from="right0E0.120.00" to="E0D0" fromLane="0" toLane="0" via=":E0_5_0" tl="E0" linkIndex="5" dir="s" state="o"/>
    <connection from="right0E0.120.00" to="E0D0" fromLane="1" toLane="1" via=":E0_5_1" tl="E0" linkIndex="6" dir="s" state="o"/>
    <connection from="right0E0.120.00" to="E0bottom4" fromLane="2" toLane="1" via=":E0_7_0" tl="E0" linkIndex="7" dir="l" state="o"/>
    <connection from="right1E1" to="right1E1.120.00" fromLane="0" toLane="0" via=":right1E1.120.00_0_0" dir="s" state="M"/>
    <connection from="right1E1" to="right1E1.120.00" fromLane="1" toLane="1" via=":right1E1.120.00_0_1" dir="s" state="M"/>
    <connection from="right1E1" to="right1E1.120.00" fromLane="1" toLane="2" via=":right1E1.120.00_0_2" dir="s" state="M"/>
    <connection from="right1E1.120.00" to="E1E2" fromLane="0" toLane="0" via=":E1_4_0" tl="E1" linkIndex="4" dir="r" state="o"/>
    <connection from="right1E1.120.00" to="E1D1" fromLane="0" toLane="0" via=":E1_5_0" tl="E1" linkIndex="5" dir="s" state="o"/>
    <connection from="right1E1.120.00" to="E1D1" fromLane="1" toLane="1" via=":E1_5_1" tl="E1" linkIndex="6" dir="s" state="o"/>
    <connection from="right1E1.120.00" to="E1E0" fromLane="2" toLane="1" via=":E1_7_0" tl="E1" linkIndex="7" dir="l" state="o"/>
    <connection from="right2E2" to="right2E2.120.00" fromLane="0" toLane="0" via=":right2E2.120.00_0_0" dir="s" state="M"/>
    <connection from="right2E2" to="right2E2.120.00" fromLane="1" toLane="1" via=":right2E2.120.00_0_1" dir="s" state="M"/>
    <connection from="right2E2" to="right2E2.120.00" fromLane="1" toLane="2" via=":right2E2.120.00_0_2" dir="s" state="M"/>
    <connection from="right2E2.120.00" to="E2top4" fromLane="0" toLane="0" via=":E2_4_0" tl="E2" linkIndex="4" dir="r" state="o"/>
    <connection from="right2E2.120.00" to="E2D2" fromLane="0" toLane="0" via=":E2_5_0" tl="E2" linkIndex="5" dir="s" state="o"/>
    <connection from="right2E2.120.00" to="E2D2" fromLane="1" toLane="1" via=":E2_5_1" tl="E2" linkIndex="6" dir="s" state="o"/>
    <connection from="right2E2.120.00" to="E2E1" fromLane="2" toLane="1" via=":E2_7_0" tl="E2" linkIndex="7" dir="l" state="o"/>
    <connection from="top0A2" to="top0A2.120.00" fromLane="0" toLane="0" via=":top0A2.120.00_0_0" dir="s" state="M"/>
    <connection from="top0A2" to="top0A2.120.00" fromLane="1" toLane="1" via=":top0A2.120.00_0_1" dir="s" state="M"/>
    <connection from="top0A2" to="top0A2.120.00" fromLane="1" toLane="2" via=":top0A2.120.00_0_2" dir="s" state="M"/>
    <connection from="top0A2.120.00" to="A2left2" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="O"/>
    <connection from="top0A2.120.00" to="A2A1" fromLane="0" toLane="0" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="top0A2.120.00" to="A2A1" fromLane="1" toLane="1" via=":A2_1_1" tl="A2" linkIndex="2" dir="s" state="O"/>
    <connection from="top0A2.120.00" to="A2B2" fromLane="2" toLane="1" via=":A2_3_0" tl="A2" linkIndex="3" dir="l" state="o"/>
    <connection from="top1B2" to="top1B2.120.00" fromLane="0" toLane="0" via=":top1B2.120.00_0_0" dir="s" state="M"/>
    <connection from="top1B2" to="top1B2.120.00" fromLane="1" toLane="1" via=":top1B2.120.00_0_1" dir="s" state="M"/>
    <connection from="top1B2" to="top1B2.120.00" fromLane="1" toLane="2" via=":top1B2.120.00_0_2" dir="s" state="M"/>
    <connection from="top1B2.120.00" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="top1B2.120.00" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="top1B2.120.00" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="top1B2.120.00" to="B2C2" fromLane="2" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="top2C2" to="top2C2.120.00" fromLane="0" toLane="0" via=":top2C2.120.00_0_0" dir="s" state="M"/>
    <connection from="top2C2" to="top2C2.120.00" fromLane="1" toLane="1" via=":top2C2.120.00_0_1" dir="s" state="M"/>
    <connection from="top2C2" to="top2C2.120.00" fromLane="1" toLane="2" via=":top2C2.120.00_0_2" dir="s" state="M"/>
    <connection from="top2C2.120.00" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="top2C2.120.00" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="top2C2.120.00" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="top2C2.120.00" to="C2D2" fromLane="2" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="top3D2" to="top3D2.120.00" fromLane="0" toLane="0" via=":top3D2.120.00_0_0" dir="s" state="M"/>
    <connection from="top3D2" to="top3D2.120.00" fromLane="1" toLane="1" via=":top3D2.120.00_0_1" dir="s" state="M"/>
    <connection from="top3D2" to="top3D2.120.00" fromLane="1" toLane="2" via=":top3D2.120.00_0_2" dir="s" state="M"/>
    <connection from="top3D2.120.00" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="top3D2.120.00" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="top3D2.120.00" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="O"/>
    <connection from="top3D2.120.00" to="D2E2" fromLane="2" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="top4E2" to="top4E2.120.00" fromLane="0" toLane="0" via=":top4E2.120.00_0_0" dir="s" state="M"/>
    <connection from="top4E2" to="top4E2.120.00" fromLane="1" toLane="1" via=":top4E2.120.00_0_1" dir="s" state="M"/>
    <connection from="top4E2" to="top4E2.120.00" fromLane="1" toLane="2" via=":top4E2.120.00_0_2" dir="s" state="M"/>
    <connection from="top4E2.120.00" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="O"/>
    <connection from="top4E2.120.00" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="O"/>
    <connection from="top4E2.120.00" to="E2E1" fromLane="1" toLane="1" via=":E2_1_1" tl="E2" linkIndex="2" dir="s" state="O"/>
    <connection from="top4E2.120.00" to="E2right2" fromLane="2" toLane="1" via=":E2_3_0" tl="E2" linkIndex="3" dir="l" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_3" to="A0B0" fromLane="0" toLane="1" via=":A0_16_0" dir="l" state="m"/>
    <connection from=":A0_16" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_7" to="A0bottom0" fromLane="0" toLane="1" via=":A0_17_0" dir="l" state="m"/>
    <connection from=":A0_17" to="A0bottom0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_8" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_11" to="A0left0" fromLane="0" toLane="1" via=":A0_18_0" dir="l" state="m"/>
    <connection from=":A0_18" to="A0left0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_12" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_15" to="A0A1" fromLane="0" toLane="1" via=":A0_19_0" dir="l" state="m"/>
    <connection from=":A0_19" to="A0A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0A1.120.00_0" to="A0A1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0A1.120.00_0" to="A0A1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0A1.120.00_0" to="A0A1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0B0.120.00_0" to="A0B0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0B0.120.00_0" to="A0B0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0B0.120.00_0" to="A0B0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" via=":A1_16_0" dir="l" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1left1" fromLane="0" toLane="1" via=":A1_18_0" dir="l" state="m"/>
    <connection from=":A1_18" to="A1left1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1A2" fromLane="0" toLane="1" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1A0.120.00_0" to="A1A0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1A0.120.00_0" to="A1A0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1A0.120.00_0" to="A1A0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1A2.120.00_0" to="A1A2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1A2.120.00_0" to="A1A2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1A2.120.00_0" to="A1A2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1B1.120.00_0" to="A1B1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1B1.120.00_0" to="A1B1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1B1.120.00_0" to="A1B1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="1" via=":A2_16_0" dir="l" state="m"/>
    <connection from=":A2_16" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_4" to="A2top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A1" fromLane="0" toLane="1" via=":A2_17_0" dir="l" state="m"/>
    <connection from=":A2_17" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_9" to="A2top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_9" to="A2top0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_11" to="A2left2" fromLane="0" toLane="1" via=":A2_18_0" dir="l" state="m"/>
    <connection from=":A2_18" to="A2left2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_12" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_15" to="A2top0" fromLane="0" toLane="1" via=":A2_19_0" dir="l" state="m"/>
    <connection from=":A2_19" to="A2top0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2A1.120.00_0" to="A2A1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2A1.120.00_0" to="A2A1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2A1.120.00_0" to="A2A1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A2B2.120.00_0" to="A2B2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2B2.120.00_0" to="A2B2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2B2.120.00_0" to="A2B2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="1" via=":B0_16_0" dir="l" state="m"/>
    <connection from=":B0_16" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0bottom1" fromLane="0" toLane="1" via=":B0_17_0" dir="l" state="m"/>
    <connection from=":B0_17" to="B0bottom1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_11" to="B0A0" fromLane="0" toLane="1" via=":B0_18_0" dir="l" state="m"/>
    <connection from=":B0_18" to="B0A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_12" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="1" via=":B0_19_0" dir="l" state="m"/>
    <connection from=":B0_19" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0A0.120.00_0" to="B0A0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0A0.120.00_0" to="B0A0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0A0.120.00_0" to="B0A0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0B1.120.00_0" to="B0B1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0B1.120.00_0" to="B0B1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0B1.120.00_0" to="B0B1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0C0.120.00_0" to="B0C0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0C0.120.00_0" to="B0C0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0C0.120.00_0" to="B0C0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1A1.120.00_0" to="B1A1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1A1.120.00_0" to="B1A1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1A1.120.00_0" to="B1A1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1B0.120.00_0" to="B1B0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B0.120.00_0" to="B1B0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1B0.120.00_0" to="B1B0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1B2.120.00_0" to="B1B2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B2.120.00_0" to="B1B2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1B2.120.00_0" to="B1B2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1C1.120.00_0" to="B1C1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1C1.120.00_0" to="B1C1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1C1.120.00_0" to="B1C1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2top1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="1" via=":B2_18_0" dir="l" state="m"/>
    <connection from=":B2_18" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_15" to="B2top1" fromLane="0" toLane="1" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2top1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2A2.120.00_0" to="B2A2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2A2.120.00_0" to="B2A2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2A2.120.00_0" to="B2A2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2B1.120.00_0" to="B2B1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2B1.120.00_0" to="B2B1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2B1.120.00_0" to="B2B1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2C2.120.00_0" to="B2C2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2C2.120.00_0" to="B2C2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2C2.120.00_0" to="B2C2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_3" to="C0D0" fromLane="0" toLane="1" via=":C0_16_0" dir="l" state="m"/>
    <connection from=":C0_16" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_7" to="C0bottom2" fromLane="0" toLane="1" via=":C0_17_0" dir="l" state="m"/>
    <connection from=":C0_17" to="C0bottom2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_8" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_11" to="C0B0" fromLane="0" toLane="1" via=":C0_18_0" dir="l" state="m"/>
    <connection from=":C0_18" to="C0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_12" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_15" to="C0C1" fromLane="0" toLane="1" via=":C0_19_0" dir="l" state="m"/>
    <connection from=":C0_19" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0B0.120.00_0" to="C0B0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0B0.120.00_0" to="C0B0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0B0.120.00_0" to="C0B0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0C1.120.00_0" to="C0C1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0C1.120.00_0" to="C0C1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0C1.120.00_0" to="C0C1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0D0.120.00_0" to="C0D0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0D0.120.00_0" to="C0D0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0D0.120.00_0" to="C0D0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1B1.120.00_0" to="C1B1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1B1.120.00_0" to="C1B1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1B1.120.00_0" to="C1B1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1C0.120.00_0" to="C1C0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1C0.120.00_0" to="C1C0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1C0.120.00_0" to="C1C0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1C2.120.00_0" to="C1C2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1C2.120.00_0" to="C1C2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1C2.120.00_0" to="C1C2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1D1.120.00_0" to="C1D1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1D1.120.00_0" to="C1D1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1D1.120.00_0" to="C1D1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2top2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="1" via=":C2_18_0" dir="l" state="m"/>
    <connection from=":C2_18" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_15" to="C2top2" fromLane="0" toLane="1" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2top2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2B2.120.00_0" to="C2B2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2B2.120.00_0" to="C2B2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2B2.120.00_0" to="C2B2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2C1.120.00_0" to="C2C1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2C1.120.00_0" to="C2C1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2C1.120.00_0" to="C2C1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2D2.120.00_0" to="C2D2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2D2.120.00_0" to="C2D2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2D2.120.00_0" to="C2D2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_3" to="D0E0" fromLane="0" toLane="1" via=":D0_16_0" dir="l" state="m"/>
    <connection from=":D0_16" to="D0E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_7" to="D0bottom3" fromLane="0" toLane="1" via=":D0_17_0" dir="l" state="m"/>
    <connection from=":D0_17" to="D0bottom3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_8" to="D0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_11" to="D0C0" fromLane="0" toLane="1" via=":D0_18_0" dir="l" state="m"/>
    <connection from=":D0_18" to="D0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_12" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_13" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_13" to="D0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_15" to="D0D1" fromLane="0" toLane="1" via=":D0_19_0" dir="l" state="m"/>
    <connection from=":D0_19" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0C0.120.00_0" to="D0C0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0C0.120.00_0" to="D0C0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0C0.120.00_0" to="D0C0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0D1.120.00_0" to="D0D1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0D1.120.00_0" to="D0D1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0D1.120.00_0" to="D0D1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0E0.120.00_0" to="D0E0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0E0.120.00_0" to="D0E0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0E0.120.00_0" to="D0E0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="1" via=":D1_16_0" dir="l" state="m"/>
    <connection from=":D1_16" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_8" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="1" via=":D1_18_0" dir="l" state="m"/>
    <connection from=":D1_18" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="1" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1C1.120.00_0" to="D1C1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1C1.120.00_0" to="D1C1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1C1.120.00_0" to="D1C1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1D0.120.00_0" to="D1D0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1D0.120.00_0" to="D1D0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1D0.120.00_0" to="D1D0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1D2.120.00_0" to="D1D2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1D2.120.00_0" to="D1D2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1D2.120.00_0" to="D1D2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1E1.120.00_0" to="D1E1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1E1.120.00_0" to="D1E1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1E1.120.00_0" to="D1E1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="1" via=":D2_16_0" dir="l" state="m"/>
    <connection from=":D2_16" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="1" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_8" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_9" to="D2top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_9" to="D2top3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="1" via=":D2_18_0" dir="l" state="m"/>
    <connection from=":D2_18" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_15" to="D2top3" fromLane="0" toLane="1" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2top3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2C2.120.00_0" to="D2C2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2C2.120.00_0" to="D2C2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2C2.120.00_0" to="D2C2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2D1.120.00_0" to="D2D1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2D1.120.00_0" to="D2D1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2D1.120.00_0" to="D2D1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2E2.120.00_0" to="D2E2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2E2.120.00_0" to="D2E2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2E2.120.00_0" to="D2E2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_3" to="E0right0" fromLane="0" toLane="1" via=":E0_16_0" dir="l" state="m"/>
    <connection from=":E0_16" to="E0right0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_4" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_5" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_5" to="E0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_7" to="E0bottom4" fromLane="0" toLane="1" via=":E0_17_0" dir="l" state="m"/>
    <connection from=":E0_17" to="E0bottom4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_8" to="E0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_9" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_9" to="E0E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_11" to="E0D0" fromLane="0" toLane="1" via=":E0_18_0" dir="l" state="m"/>
    <connection from=":E0_18" to="E0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_12" to="E0bottom4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_13" to="E0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_13" to="E0right0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_15" to="E0E1" fromLane="0" toLane="1" via=":E0_19_0" dir="l" state="m"/>
    <connection from=":E0_19" to="E0E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0D0.120.00_0" to="E0D0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0D0.120.00_0" to="E0D0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0D0.120.00_0" to="E0D0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E0E1.120.00_0" to="E0E1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0E1.120.00_0" to="E0E1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0E1.120.00_0" to="E0E1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1right1" fromLane="0" toLane="1" via=":E1_16_0" dir="l" state="m"/>
    <connection from=":E1_16" to="E1right1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_7" to="E1E0" fromLane="0" toLane="1" via=":E1_17_0" dir="l" state="m"/>
    <connection from=":E1_17" to="E1E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_8" to="E1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_11" to="E1D1" fromLane="0" toLane="1" via=":E1_18_0" dir="l" state="m"/>
    <connection from=":E1_18" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_12" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_13" to="E1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_13" to="E1right1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_15" to="E1E2" fromLane="0" toLane="1" via=":E1_19_0" dir="l" state="m"/>
    <connection from=":E1_19" to="E1E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1D1.120.00_0" to="E1D1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1D1.120.00_0" to="E1D1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1D1.120.00_0" to="E1D1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E1E0.120.00_0" to="E1E0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1E0.120.00_0" to="E1E0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1E0.120.00_0" to="E1E0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E1E2.120.00_0" to="E1E2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1E2.120.00_0" to="E1E2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1E2.120.00_0" to="E1E2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2right2" fromLane="0" toLane="1" via=":E2_16_0" dir="l" state="m"/>
    <connection from=":E2_16" to="E2right2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_4" to="E2top4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_7" to="E2E1" fromLane="0" toLane="1" via=":E2_17_0" dir="l" state="m"/>
    <connection from=":E2_17" to="E2E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_8" to="E2right2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_9" to="E2top4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_9" to="E2top4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_11" to="E2D2" fromLane="0" toLane="1" via=":E2_18_0" dir="l" state="m"/>
    <connection from=":E2_18" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_12" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_13" to="E2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_13" to="E2right2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_15" to="E2top4" fromLane="0" toLane="1" via=":E2_19_0" dir="l" state="m"/>
    <connection from=":E2_19" to="E2top4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2D2.120.00_0" to="E2D2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2D2.120.00_0" to="E2D2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2D2.120.00_0" to="E2D2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E2E1.120.00_0" to="E2E1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2E1.120.00_0" to="E2E1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2E1.120.00_0" to="E2E1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom0A0.120.00_0" to="bottom0A0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom0A0.120.00_0" to="bottom0A0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom0A0.120.00_0" to="bottom0A0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom1B0.120.00_0" to="bottom1B0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom1B0.120.00_0" to="bottom1B0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom1B0.120.00_0" to="bottom1B0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom2C0.120.00_0" to="bottom2C0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom2C0.120.00_0" to="bottom2C0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom2C0.120.00_0" to="bottom2C0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom3D0.120.00_0" to="bottom3D0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom3D0.120.00_0" to="bottom3D0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom3D0.120.00_0" to="bottom3D0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom4E0.120.00_0" to="bottom4E0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom4E0.120.00_0" to="bottom4E0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom4E0.120.00_0" to="bottom4E0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":left0A0.120.00_0" to="left0A0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left0A0.120.00_0" to="left0A0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left0A0.120.00_0" to="left0A0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":left1A1.120.00_0" to="left1A1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left1A1.120.00_0" to="left1A1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left1A1.120.00_0" to="left1A1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":left2A2.120.00_0" to="left2A2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left2A2.120.00_0" to="left2A2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left2A2.120.00_0" to="left2A2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":right0E0.120.00_0" to="right0E0.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right0E0.120.00_0" to="right0E0.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right0E0.120.00_0" to="right0E0.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":right1E1.120.00_0" to="right1E1.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right1E1.120.00_0" to="right1E1.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right1E1.120.00_0" to="right1E1.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":right2E2.120.00_0" to="right2E2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right2E2.120.00_0" to="right2E2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right2E2.120.00_0" to="right2E2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top0A2.120.00_0" to="top0A2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top0A2.120.00_0" to="top0A2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top0A2.120.00_0" to="top0A2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top1B2.120.00_0" to="top1B2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top1B2.120.00_0" to="top1B2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top1B2.120.00_0" to="top1B2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top2C2.120.00_0" to="top2C2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top2C2.120.00_0" to="top2C2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top2C2.120.00_0" to="top2C2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top3D2.120.00_0" to="top3D2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top3D2.120.00_0" to="top3D2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top3D2.120.00_0" to="top3D2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top4E2.120.00_0" to="top4E2.120.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top4E2.120.00_0" to="top4E2.120.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top4E2.120.00_0" to="top4E2.120.00" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
