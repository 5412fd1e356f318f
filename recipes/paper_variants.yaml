# The paper's three ways to a policy for people (Fig. 8), from the shipped pretraining:
#   a  from scratch on worlds with people, transfer reward (stage pretrain, reward transfer)
#   b  pretrained, fine-tuned with the original reward             (reward static)
#   c  pretrained, fine-tuned with the APF + TTC transfer reward   (reward transfer)
# a and c run 240k steps within 60 min, b 150k; the shipped b_static and c_transfer were
# seeds 2 and 3 of these.
#   bin/cae-explore sweep recipes/paper_variants.yaml --out runs/sweeps/paper_variants
stage: transfer
train:
  world: worlds/train_dynamic.yaml
  init: models/pretrained_checkpoint.pt
  steps: 240000
  max_minutes: 60
grid:
  reward: [static, transfer]
seeds: [0, 1, 2]
evaluate:
  episodes: 50
