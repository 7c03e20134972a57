<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="k0"    from="k_a" to="k_b" type="road"/>
    <edge id="kink"  from="k_b" to="k_c" type="road"/>
    <edge id="k1"    from="k_c" to="k_d" type="road"/>
    <edge id="z0"    from="z_a" to="z_b" type="road"/>
    <edge id="zero"  from="z_b" to="z_c" type="road"/>
    <edge id="z1"    from="z_c" to="z_d" type="road"/>
    <edge id="s0"    from="s_a" to="s_b" type="road"/>
    <edge id="same"  from="s_b" to="s_c" type="road"/>
    <edge id="s1"    from="s_c" to="s_d" type="road"/>
</edges>
