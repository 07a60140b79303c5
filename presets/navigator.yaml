# preset navigator: the default agent, navigating on its own map (beyond the paper). See
# docs/presets.md for what each entry does and the ablation table.
