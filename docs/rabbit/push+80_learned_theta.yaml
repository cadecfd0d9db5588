# The quadruped's gait for seed 001's +80 N scenario (flat, μ 0.75, E2), learned at +80 N
# itself: PI²-WG's θ after 40 updates of 20 s rollouts at +80 N with the seed's three gait
# features in the cost (scripts/quadruped_pi2/features.yaml) and ρ 1e-4 → 1e-5, started from
# docs/rabbit/push+80_theta.yaml (the θ learned at +60 N) with its lean of −0.8 rad:
#   FEATURES=scripts/quadruped_pi2/features.yaml START=docs/rabbit/push+80_theta.yaml LEAN="-0.8 rad" \
#     FIRST=80 RHO=1e-4 RHO_END=1e-5 UPDATES=40 DURATION=20s OUT=out/p80 bash scripts/quadruped_pi2.sh push+80
# (36 min on 2 cores shared with a CI run; 192 of 440 rollouts fell). 80 s: 192 / 170 steps,
# 0.856 m/s, no fall; also with lean −0.75 rad (206 / 183), not with −0.7, −0.85 or −0.9 rad.
# docs/rabbit.md "The seed's gait features". Use:
#   spinet run networks/quadruped.yaml --set "push=80 N" --set "lean=-0.8 rad" \
#     --set-file scripts/quadruped_pi2/E2.yaml --set-file docs/rabbit/push+80_learned_theta.yaml --duration 80s
# spinet optimize networks/quadruped.yaml --method pi2: θ after 40 updates
vc1.b1.coefficients[0]: 3.548134501970187 rad
vc1.b1.coefficients[1]: 3.657666743454752 rad
vc1.b1.coefficients[2]: 3.382801889110429 rad
vc1.b1.coefficients[3]: 3.466839726876689 rad
vc1.b1.coefficients[4]: 2.9075602889710117 rad
vc1.b1.coefficients[5]: 3.0795596451786027 rad
vc1.b1.coefficients[6]: 3.145973207164324 rad
vc1.b2.coefficients[0]: 3.1448108402734314 rad
vc1.b2.coefficients[1]: 3.2988448886346475 rad
vc1.b2.coefficients[2]: 2.9814763422978503 rad
vc1.b2.coefficients[3]: 3.0894883953423276 rad
vc1.b2.coefficients[4]: 2.879634270957395 rad
vc1.b2.coefficients[5]: 3.4052843247219338 rad
vc1.b2.coefficients[6]: 3.5893826804850395 rad
vc1.b3.coefficients[0]: 0.33535401901868517 rad
vc1.b3.coefficients[1]: 0.41128157233835155 rad
vc1.b3.coefficients[2]: 0.5056504124642276 rad
vc1.b3.coefficients[3]: 0.43580280748875294 rad
vc1.b3.coefficients[4]: 0.2893531840737753 rad
vc1.b3.coefficients[5]: 0.13813039154070533 rad
vc1.b3.coefficients[6]: 0.25798672164675557 rad
vc1.b4.coefficients[0]: 0.21889677227124366 rad
vc1.b4.coefficients[1]: 0.3921035712362738 rad
vc1.b4.coefficients[2]: 0.6762214045122223 rad
vc1.b4.coefficients[3]: 0.7233588469956538 rad
vc1.b4.coefficients[4]: 1.3260619310701816 rad
vc1.b4.coefficients[5]: 1.0835401902459525 rad
vc1.b4.coefficients[6]: 0.6772704045027749 rad
vc2.b1.coefficients[0]: 3.576393438097871 rad
vc2.b1.coefficients[1]: 3.683621530740175 rad
vc2.b1.coefficients[2]: 3.4862321077984 rad
vc2.b1.coefficients[3]: 3.546774214317535 rad
vc2.b1.coefficients[4]: 2.93454571714719 rad
vc2.b1.coefficients[5]: 3.010284679053995 rad
vc2.b1.coefficients[6]: 2.941022997544565 rad
vc2.b2.coefficients[0]: 3.166747378830876 rad
vc2.b2.coefficients[1]: 3.463215080896465 rad
vc2.b2.coefficients[2]: 3.250639287147641 rad
vc2.b2.coefficients[3]: 3.3952763844310376 rad
vc2.b2.coefficients[4]: 3.0880106611639717 rad
vc2.b2.coefficients[5]: 3.2773009666706043 rad
vc2.b2.coefficients[6]: 3.4703574008454496 rad
vc2.b3.coefficients[0]: 0.2900581404719837 rad
vc2.b3.coefficients[1]: 0.28119340817573657 rad
vc2.b3.coefficients[2]: 0.4748454639233523 rad
vc2.b3.coefficients[3]: 0.4058166349802881 rad
vc2.b3.coefficients[4]: 0.34770179810863705 rad
vc2.b3.coefficients[5]: 0.1157799301385472 rad
vc2.b3.coefficients[6]: 0.28137441883628 rad
vc2.b4.coefficients[0]: 0.2835821679601206 rad
vc2.b4.coefficients[1]: 0.40436189231880637 rad
vc2.b4.coefficients[2]: 0.44490417475980815 rad
vc2.b4.coefficients[3]: 0.40087515467252416 rad
vc2.b4.coefficients[4]: 0.9252941010022224 rad
vc2.b4.coefficients[5]: 0.6889015575124315 rad
vc2.b4.coefficients[6]: 0.4257585029492768 rad
