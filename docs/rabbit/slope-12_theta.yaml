# The quadruped's gait for seed 001's −15° scenario (μ 0.6, E3), as far as it was reached:
# PI²-WG's θ at −12°, learned by
#   LEAN="-0.2 rad" FIRST=6 bash scripts/quadruped_pi2.sh slope-15
# (stages of 1.5° from −6°, each 30 updates of 8 s rollouts; this is stage 4's θ; −13.5° and
# −12.75° fell within 8 s, −12.375° at 10.9 s of 80): docs/rabbit.md "A lean and a told push:
# −60 N and +80 N reached". Use:
#   spinet run networks/quadruped.yaml --set "slope=-12 deg" --set friction=0.6 --set "lean=-0.2 rad" \
#     --set-file scripts/quadruped_pi2/E3.yaml --set-file docs/rabbit/slope-12_theta.yaml --duration 80s
vc1.b1.coefficients[0]: 3.593523911589263 rad
vc1.b1.coefficients[1]: 3.656990199168412 rad
vc1.b1.coefficients[2]: 3.453671227927421 rad
vc1.b1.coefficients[3]: 3.463354570240045 rad
vc1.b1.coefficients[4]: 2.945997551175023 rad
vc1.b1.coefficients[5]: 2.9935830868732887 rad
vc1.b1.coefficients[6]: 3.159917486158607 rad
vc1.b2.coefficients[0]: 3.099921745253926 rad
vc1.b2.coefficients[1]: 3.2779104033075717 rad
vc1.b2.coefficients[2]: 3.1210921950328503 rad
vc1.b2.coefficients[3]: 3.285785980111876 rad
vc1.b2.coefficients[4]: 2.989632561085674 rad
vc1.b2.coefficients[5]: 3.3572328418531687 rad
vc1.b2.coefficients[6]: 3.484544246564264 rad
vc1.b3.coefficients[0]: 0.28516729742448094 rad
vc1.b3.coefficients[1]: 0.3265520443462783 rad
vc1.b3.coefficients[2]: 0.4535921995274761 rad
vc1.b3.coefficients[3]: 0.37998561923484886 rad
vc1.b3.coefficients[4]: 0.2914201495279117 rad
vc1.b3.coefficients[5]: 0.210479751439471 rad
vc1.b3.coefficients[6]: 0.3404790406801932 rad
vc1.b4.coefficients[0]: 0.4140513339906779 rad
vc1.b4.coefficients[1]: 0.47682390656105317 rad
vc1.b4.coefficients[2]: 0.6196988302024333 rad
vc1.b4.coefficients[3]: 0.45230008348208955 rad
vc1.b4.coefficients[4]: 1.0278659824243936 rad
vc1.b4.coefficients[5]: 0.7918595337110997 rad
vc1.b4.coefficients[6]: 0.4217500666614954 rad
vc2.b1.coefficients[0]: 3.5091578869099904 rad
vc2.b1.coefficients[1]: 3.6407092857235974 rad
vc2.b1.coefficients[2]: 3.449188875691257 rad
vc2.b1.coefficients[3]: 3.491454876969686 rad
vc2.b1.coefficients[4]: 2.952236144799435 rad
vc2.b1.coefficients[5]: 2.988098157222496 rad
vc2.b1.coefficients[6]: 3.127818359994791 rad
vc2.b2.coefficients[0]: 3.1529146788017552 rad
vc2.b2.coefficients[1]: 3.331556772871143 rad
vc2.b2.coefficients[2]: 3.1882380093087597 rad
vc2.b2.coefficients[3]: 3.4021448377039643 rad
vc2.b2.coefficients[4]: 3.11468279994558 rad
vc2.b2.coefficients[5]: 3.4931327657566578 rad
vc2.b2.coefficients[6]: 3.548875896108361 rad
vc2.b3.coefficients[0]: 0.2924642862416998 rad
vc2.b3.coefficients[1]: 0.3004981835175273 rad
vc2.b3.coefficients[2]: 0.42246092120046785 rad
vc2.b3.coefficients[3]: 0.3690296928189091 rad
vc2.b3.coefficients[4]: 0.28833708957712667 rad
vc2.b3.coefficients[5]: 0.21535267292659768 rad
vc2.b3.coefficients[6]: 0.35050733085826763 rad
vc2.b4.coefficients[0]: 0.3248645636684371 rad
vc2.b4.coefficients[1]: 0.3516175101638813 rad
vc2.b4.coefficients[2]: 0.5465370017773997 rad
vc2.b4.coefficients[3]: 0.4273108438428821 rad
vc2.b4.coefficients[4]: 1.0453757342206327 rad
vc2.b4.coefficients[5]: 0.7870677857746928 rad
vc2.b4.coefficients[6]: 0.3800436789797825 rad
