# The quadruped's gait for seed 001's −15° scenario (μ 0.6, E3) at its full value: PI²-WG's θ,
# learned with the seed's three gait features in the cost (speed, required friction, peak
# torque: scripts/quadruped_pi2/features.yaml) and a smaller noise (ρ 1e-4 → 1e-5), from the
# −12° gait docs/rabbit/slope-12_theta.yaml, in two runs:
#   FEATURES=scripts/quadruped_pi2/features.yaml START=docs/rabbit/slope-12_theta.yaml LEAN="-0.2 rad" \
#     FIRST=12 STEP=0.75 RHO=1e-4 RHO_END=1e-5 UPDATES=40 OUT=out/m15 bash scripts/quadruped_pi2.sh slope-15
#   (stages −12°, −12.75°, −13.5°, −14.25°, −15°, 40 updates of 8 s rollouts each, 18 min; every
#   stage's θ walks 8 s, −14.25°'s walks 80 s, −15°'s falls at 15 s of 80), then 40 updates of
#   20 s rollouts at −15° itself (4 min):
#   FEATURES=scripts/quadruped_pi2/features.yaml START=out/m15/slope-15/stage4/theta.yaml LEAN="-0.2 rad" \
#     FIRST=15 RHO=1e-4 RHO_END=1e-5 UPDATES=40 DURATION=20s OUT=out/m15b bash scripts/quadruped_pi2.sh slope-15
# This is the second run's θ: docs/rabbit.md "The seed's gait features: −15° reached". Use:
#   spinet run networks/quadruped.yaml --set "slope=-15 deg" --set friction=0.6 --set "lean=-0.2 rad" \
#     --set-file scripts/quadruped_pi2/E3.yaml --set-file docs/rabbit/slope-15_theta.yaml --duration 80s
# spinet optimize networks/quadruped.yaml --method pi2: θ after 40 updates
vc1.b1.coefficients[0]: 3.5901974090657722 rad
vc1.b1.coefficients[1]: 3.6680249950833215 rad
vc1.b1.coefficients[2]: 3.469412239809269 rad
vc1.b1.coefficients[3]: 3.4589300153864038 rad
vc1.b1.coefficients[4]: 2.9442761301940528 rad
vc1.b1.coefficients[5]: 2.9671196155549304 rad
vc1.b1.coefficients[6]: 3.157580666486723 rad
vc1.b2.coefficients[0]: 3.1015371316443896 rad
vc1.b2.coefficients[1]: 3.2683254067400966 rad
vc1.b2.coefficients[2]: 3.1234501048926866 rad
vc1.b2.coefficients[3]: 3.2703119132298033 rad
vc1.b2.coefficients[4]: 2.9466701909801256 rad
vc1.b2.coefficients[5]: 3.3058269441886714 rad
vc1.b2.coefficients[6]: 3.493257378708801 rad
vc1.b3.coefficients[0]: 0.27513426833892496 rad
vc1.b3.coefficients[1]: 0.3286662411874104 rad
vc1.b3.coefficients[2]: 0.4543430755192559 rad
vc1.b3.coefficients[3]: 0.3862002951697578 rad
vc1.b3.coefficients[4]: 0.283700113073874 rad
vc1.b3.coefficients[5]: 0.19807892422984116 rad
vc1.b3.coefficients[6]: 0.3639856900512386 rad
vc1.b4.coefficients[0]: 0.43477003306676665 rad
vc1.b4.coefficients[1]: 0.47383907287967564 rad
vc1.b4.coefficients[2]: 0.6270510311319193 rad
vc1.b4.coefficients[3]: 0.4540565988838991 rad
vc1.b4.coefficients[4]: 1.0250891187314544 rad
vc1.b4.coefficients[5]: 0.8056846905634616 rad
vc1.b4.coefficients[6]: 0.4686862305742202 rad
vc2.b1.coefficients[0]: 3.497847212059158 rad
vc2.b1.coefficients[1]: 3.622903390610081 rad
vc2.b1.coefficients[2]: 3.4447409113781333 rad
vc2.b1.coefficients[3]: 3.51032993247831 rad
vc2.b1.coefficients[4]: 2.9858425985389307 rad
vc2.b1.coefficients[5]: 3.018296379096932 rad
vc2.b1.coefficients[6]: 3.125240448991442 rad
vc2.b2.coefficients[0]: 3.1385795507096788 rad
vc2.b2.coefficients[1]: 3.334945742644652 rad
vc2.b2.coefficients[2]: 3.1880113134011077 rad
vc2.b2.coefficients[3]: 3.4083475871099247 rad
vc2.b2.coefficients[4]: 3.1286952805217285 rad
vc2.b2.coefficients[5]: 3.5213268400134385 rad
vc2.b2.coefficients[6]: 3.507177283497799 rad
vc2.b3.coefficients[0]: 0.2823283501252035 rad
vc2.b3.coefficients[1]: 0.29940423663808124 rad
vc2.b3.coefficients[2]: 0.4109786277913499 rad
vc2.b3.coefficients[3]: 0.34954847699554337 rad
vc2.b3.coefficients[4]: 0.259334637274533 rad
vc2.b3.coefficients[5]: 0.19447016985365445 rad
vc2.b3.coefficients[6]: 0.3554835770192133 rad
vc2.b4.coefficients[0]: 0.3174074629611344 rad
vc2.b4.coefficients[1]: 0.35121898997218637 rad
vc2.b4.coefficients[2]: 0.5604720172234698 rad
vc2.b4.coefficients[3]: 0.4509111389753216 rad
vc2.b4.coefficients[4]: 1.0416142860766093 rad
vc2.b4.coefficients[5]: 0.7935462630217881 rad
vc2.b4.coefficients[6]: 0.37854493249441146 rad
