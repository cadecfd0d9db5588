# The quadruped's gait for seed 001's +80 N scenario (Table 4: flat, μ 0.75, E2): PI²-WG's θ
# learned at +60 N by
#   LEAN="-0.4 rad" FIRST=20 bash scripts/quadruped_pi2.sh push+80
# (stages of 5 N from +20 N, each 30 updates of 8 s rollouts; this is stage 8's θ, at +60 N,
# the last whose θ walked; +61.25 … +65 N fell), then leaned back 0.8 rad instead of 0.4 (a
# one-parameter sweep; the θ PI² then learned at +80 N fell at 64.7 s of 80): docs/rabbit.md
# "A lean and a told push: −60 N and +80 N reached". Use:
#   spinet run networks/quadruped.yaml --set "push=80 N" --set "lean=-0.8 rad" \
#     --set-file scripts/quadruped_pi2/E2.yaml --set-file docs/rabbit/push+80_theta.yaml --duration 80s
vc1.b1.coefficients[0]: 3.543814107839501 rad
vc1.b1.coefficients[1]: 3.66826375850773 rad
vc1.b1.coefficients[2]: 3.387926165630107 rad
vc1.b1.coefficients[3]: 3.4676965659576533 rad
vc1.b1.coefficients[4]: 2.906389199713723 rad
vc1.b1.coefficients[5]: 3.0790805428581636 rad
vc1.b1.coefficients[6]: 3.144854254190166 rad
vc1.b2.coefficients[0]: 3.1420145378835054 rad
vc1.b2.coefficients[1]: 3.299492215172343 rad
vc1.b2.coefficients[2]: 2.9886157943622007 rad
vc1.b2.coefficients[3]: 3.102469615008147 rad
vc1.b2.coefficients[4]: 2.8933885043957663 rad
vc1.b2.coefficients[5]: 3.41464366853379 rad
vc1.b2.coefficients[6]: 3.590901685803362 rad
vc1.b3.coefficients[0]: 0.3346761014905043 rad
vc1.b3.coefficients[1]: 0.41225004982307323 rad
vc1.b3.coefficients[2]: 0.5075035834059375 rad
vc1.b3.coefficients[3]: 0.4361616263700995 rad
vc1.b3.coefficients[4]: 0.2894096479508914 rad
vc1.b3.coefficients[5]: 0.14176243501302332 rad
vc1.b3.coefficients[6]: 0.2605433512619558 rad
vc1.b4.coefficients[0]: 0.22221867238565976 rad
vc1.b4.coefficients[1]: 0.3840650431704764 rad
vc1.b4.coefficients[2]: 0.668192827015195 rad
vc1.b4.coefficients[3]: 0.7224693422438914 rad
vc1.b4.coefficients[4]: 1.3278938730469367 rad
vc1.b4.coefficients[5]: 1.092138637724696 rad
vc1.b4.coefficients[6]: 0.6569800316624989 rad
vc2.b1.coefficients[0]: 3.575472467616821 rad
vc2.b1.coefficients[1]: 3.6753188517775692 rad
vc2.b1.coefficients[2]: 3.4865330579583635 rad
vc2.b1.coefficients[3]: 3.5444361917004303 rad
vc2.b1.coefficients[4]: 2.9320250732132096 rad
vc2.b1.coefficients[5]: 3.0145332007614303 rad
vc2.b1.coefficients[6]: 2.9511773545113766 rad
vc2.b2.coefficients[0]: 3.1657831743451084 rad
vc2.b2.coefficients[1]: 3.4622675970723265 rad
vc2.b2.coefficients[2]: 3.2580894592067167 rad
vc2.b2.coefficients[3]: 3.391005797163963 rad
vc2.b2.coefficients[4]: 3.0868719085855445 rad
vc2.b2.coefficients[5]: 3.2767159158009185 rad
vc2.b2.coefficients[6]: 3.467023915929516 rad
vc2.b3.coefficients[0]: 0.2937186637954685 rad
vc2.b3.coefficients[1]: 0.28543556418286575 rad
vc2.b3.coefficients[2]: 0.4747135117489609 rad
vc2.b3.coefficients[3]: 0.40429240722186605 rad
vc2.b3.coefficients[4]: 0.3453106552967429 rad
vc2.b3.coefficients[5]: 0.11439862997918814 rad
vc2.b3.coefficients[6]: 0.27835557748494777 rad
vc2.b4.coefficients[0]: 0.2876506339554305 rad
vc2.b4.coefficients[1]: 0.4477696070418362 rad
vc2.b4.coefficients[2]: 0.464040960351264 rad
vc2.b4.coefficients[3]: 0.40451171551784776 rad
vc2.b4.coefficients[4]: 0.9194300267159339 rad
vc2.b4.coefficients[5]: 0.6874833770598305 rad
vc2.b4.coefficients[6]: 0.4197547596525795 rad
