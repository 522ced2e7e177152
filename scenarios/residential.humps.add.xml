<?xml version="1.0" encoding="UTF-8"?>
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <poi id="h1" type="speed_hump" lane="A1B1_0" pos="68.600" color="yellow">
        <param key="profile" value="sinusoidal" />
        <param key="height_m" value="0.075" />
        <param key="length_m" value="3.7" />
        <param key="both_directions" value="true" />
    </poi>
    <poi id="h2" type="speed_hump" lane="B1C1_0" pos="68.600" color="yellow">
        <param key="profile" value="sinusoidal" />
        <param key="height_m" value="0.075" />
        <param key="length_m" value="3.7" />
        <param key="both_directions" value="true" />
    </poi>
    <poi id="h3" type="speed_hump" lane="C1D1_0" pos="68.600" color="yellow">
        <param key="profile" value="sinusoidal" />
        <param key="height_m" value="0.075" />
        <param key="length_m" value="3.7" />
        <param key="both_directions" value="true" />
    </poi>
</additional>
