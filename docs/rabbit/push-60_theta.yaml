# The quadruped's gait learned for seed 001's −60 N scenario (Table 4: flat, μ 0.75, E1), by
#   LEAN="0.8 rad" FIRST=30 bash scripts/quadruped_pi2.sh push-60
# (PI²-WG in stages of 5 N from −30 N, each 30 updates of 8 s rollouts; this is stage 6's θ,
# at −60 N; docs/rabbit.md "A lean and a told push: −60 N and +80 N reached"; add
# OUT=out/quadruped_pi2_lean0.8 to keep it apart). Use with its lean and model error:
#   spinet run networks/quadruped.yaml --set "push=-60 N" --set "lean=0.8 rad" \
#     --set-file scripts/quadruped_pi2/E1.yaml --set-file docs/rabbit/push-60_theta.yaml --duration 80s
vc1.b1.coefficients[0]: 3.414864042703908 rad
vc1.b1.coefficients[1]: 3.628210534611006 rad
vc1.b1.coefficients[2]: 3.332403301144131 rad
vc1.b1.coefficients[3]: 3.3615828085078476 rad
vc1.b1.coefficients[4]: 2.7991616585011445 rad
vc1.b1.coefficients[5]: 2.932700252047482 rad
vc1.b1.coefficients[6]: 3.0468662471751027 rad
vc1.b2.coefficients[0]: 3.0920539959178157 rad
vc1.b2.coefficients[1]: 3.3322089025374297 rad
vc1.b2.coefficients[2]: 3.055638413766721 rad
vc1.b2.coefficients[3]: 3.203077808309411 rad
vc1.b2.coefficients[4]: 2.9244318723885283 rad
vc1.b2.coefficients[5]: 3.4187039501288004 rad
vc1.b2.coefficients[6]: 3.499302342641844 rad
vc1.b3.coefficients[0]: 0.16155582962812345 rad
vc1.b3.coefficients[1]: 0.3728403145139071 rad
vc1.b3.coefficients[2]: 0.4777763447279816 rad
vc1.b3.coefficients[3]: 0.3989158421748298 rad
vc1.b3.coefficients[4]: 0.2798547196953429 rad
vc1.b3.coefficients[5]: 0.16188970837072694 rad
vc1.b3.coefficients[6]: 0.2725300068476343 rad
vc1.b4.coefficients[0]: 0.006035271862416881 rad
vc1.b4.coefficients[1]: 0.5427782612337451 rad
vc1.b4.coefficients[2]: 0.9668217818739115 rad
vc1.b4.coefficients[3]: 0.9715933321449988 rad
vc1.b4.coefficients[4]: 1.5597161639897443 rad
vc1.b4.coefficients[5]: 1.1779993146389702 rad
vc1.b4.coefficients[6]: 0.736986116918813 rad
vc2.b1.coefficients[0]: 3.4387011420498452 rad
vc2.b1.coefficients[1]: 3.6781339953841115 rad
vc2.b1.coefficients[2]: 3.4807224922776303 rad
vc2.b1.coefficients[3]: 3.579770010406663 rad
vc2.b1.coefficients[4]: 3.0042246364438157 rad
vc2.b1.coefficients[5]: 3.078957060014048 rad
vc2.b1.coefficients[6]: 2.9997976290586443 rad
vc2.b2.coefficients[0]: 3.0045819449935958 rad
vc2.b2.coefficients[1]: 3.3285038939974365 rad
vc2.b2.coefficients[2]: 3.2417122653441393 rad
vc2.b2.coefficients[3]: 3.4069123631866156 rad
vc2.b2.coefficients[4]: 2.9754080135800884 rad
vc2.b2.coefficients[5]: 3.248461306447621 rad
vc2.b2.coefficients[6]: 3.2922318768936605 rad
vc2.b3.coefficients[0]: 0.29471241202352505 rad
vc2.b3.coefficients[1]: 0.3055649200077707 rad
vc2.b3.coefficients[2]: 0.40585186376058746 rad
vc2.b3.coefficients[3]: 0.3808787189484067 rad
vc2.b3.coefficients[4]: 0.34275666312158354 rad
vc2.b3.coefficients[5]: 0.2735708069861054 rad
vc2.b3.coefficients[6]: 0.3008097639918936 rad
vc2.b4.coefficients[0]: -0.06300817940720685 rad
vc2.b4.coefficients[1]: 0.26477084819684144 rad
vc2.b4.coefficients[2]: 0.540101418247593 rad
vc2.b4.coefficients[3]: 0.47157167573324354 rad
vc2.b4.coefficients[4]: 1.0480508108901063 rad
vc2.b4.coefficients[5]: 0.6903774325476824 rad
vc2.b4.coefficients[6]: 0.34330564358914045 rad
