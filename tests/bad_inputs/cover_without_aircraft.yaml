ground_cover: {preset: fine_dust}
