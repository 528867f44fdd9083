<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja_JP" sourcelanguage="en">
<context>
    <name>AsfAmcReader</name>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>line longer than %1 bytes</source>
        <translation>行が %1 バイトを超えています</translation>
    </message>
    <message>
        <source>%1, line %2: %3</source>
        <translation>%1、%2 行目: %3</translation>
    </message>
    <message>
        <source>bone definition without &quot;end&quot;</source>
        <translation>ボーンの定義に &quot;end&quot; がありません</translation>
    </message>
    <message>
        <source>the file ends inside a bone definition</source>
        <translation>ボーンの定義の途中でファイルが終わっています</translation>
    </message>
    <message>
        <source>%1 needs three numbers</source>
        <translation>%1 には数値が 3 つ必要です</translation>
    </message>
    <message>
        <source>%1 is not a number</source>
        <translation>%1 は数値ではありません</translation>
    </message>
    <message>
        <source>bad channel %1</source>
        <translation>不正なチャンネル %1</translation>
    </message>
    <message>
        <source>%1 needs one value</source>
        <translation>%1 には値が 1 つ必要です</translation>
    </message>
    <message>
        <source>unknown angle unit %1</source>
        <translation>不明な角度の単位 %1</translation>
    </message>
    <message>
        <source>%1 is not a usable unit</source>
        <translation>%1 は使用できる単位ではありません</translation>
    </message>
    <message>
        <source>bad root axis order</source>
        <translation>ルートの軸の順序が不正です</translation>
    </message>
    <message>
        <source>&quot;begin&quot; inside a bone, or over %1 bones</source>
        <translation>ボーンの中に &quot;begin&quot; があるか、ボーンが %1 個を超えています</translation>
    </message>
    <message>
        <source>%1 outside begin/end</source>
        <translation>%1 が begin/end の外にあります</translation>
    </message>
    <message>
        <source>limits must be (min max) pairs of numbers</source>
        <translation>limits は (最小 最大) の数値の組で指定してください</translation>
    </message>
    <message>
        <source>more limits than dofs</source>
        <translation>limits の数が自由度 (dof) より多くなっています</translation>
    </message>
    <message>
        <source>bone without name, direction or length</source>
        <translation>名前・方向・長さのいずれかがないボーンがあります</translation>
    </message>
    <message>
        <source>%1 limits for %2 dofs</source>
        <translation>自由度 %2 に対して limits が %1 個あります</translation>
    </message>
    <message>
        <source>missing or repeated bone name</source>
        <translation>ボーン名がないか、重複しています</translation>
    </message>
    <message>
        <source>bad bone length</source>
        <translation>ボーンの長さが不正です</translation>
    </message>
    <message>
        <source>bad axis order</source>
        <translation>軸の順序が不正です</translation>
    </message>
    <message>
        <source>unknown bone %1</source>
        <translation>不明なボーン %1</translation>
    </message>
    <message>
        <source>bone %1 has two parents</source>
        <translation>ボーン %1 に親が 2 つあります</translation>
    </message>
    <message>
        <source>bone %1 is not in the hierarchy</source>
        <translation>ボーン %1 が階層に含まれていません</translation>
    </message>
    <message>
        <source>bone %1 has no direction</source>
        <translation>ボーン %1 に方向がありません</translation>
    </message>
    <message>
        <source>bone %1 is in a cycle</source>
        <translation>ボーン %1 が循環参照になっています</translation>
    </message>
    <message>
        <source>more than %1 joint-frames</source>
        <translation>関節数×フレーム数が %1 を超えています</translation>
    </message>
    <message>
        <source>bone values before the first frame number</source>
        <translation>最初のフレーム番号より前にボーンの値があります</translation>
    </message>
    <message>
        <source>%1 has %2 values, expected %3</source>
        <translation>%1 の値が %2 個あります (%3 個のはずです)</translation>
    </message>
    <message>
        <source>%1 appears twice in one frame</source>
        <translation>%1 が同じフレーム内で重複しています</translation>
    </message>
    <message>
        <source>%1 is not a finite number</source>
        <translation>%1 は有限の数値ではありません</translation>
    </message>
    <message>
        <source>no frames</source>
        <translation>フレームがありません</translation>
    </message>
    <message>
        <source>the last frame has %1 bones, the others at least %2: truncated file?</source>
        <translation>最後のフレームのボーンは %1 個ですが、ほかのフレームには %2 個以上あります。ファイルが途中で切れていませんか?</translation>
    </message>
    <message>
        <source>%1: frame rate %2 is not usable</source>
        <translation>%1: フレームレート %2 は使用できません</translation>
    </message>
</context>
<context>
    <name>AssimpImporter</name>
    <message>
        <source>%1: the animation drives no node of the scene</source>
        <translation>%1: アニメーションがシーンのどのノードも動かしていません</translation>
    </message>
    <message>
        <source>%1: a key time is not finite</source>
        <translation>%1: キーの時刻が有限の値ではありません</translation>
    </message>
    <message>
        <source>%1: no skeleton found</source>
        <translation>%1: スケルトンが見つかりません</translation>
    </message>
    <message>
        <source>%1: the animation would last %2 hours</source>
        <translation>%1: アニメーションの長さが %2 時間になってしまいます</translation>
    </message>
    <message>
        <source>%1: %2 frames is more than can be loaded</source>
        <translation>%1: %2 フレームは読み込める量を超えています</translation>
    </message>
    <message>
        <source>%1: the file holds neither an animation nor a skeleton</source>
        <translation>%1: ファイルにアニメーションもスケルトンも含まれていません</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1: ファイルがありません</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: joint &quot;%2&quot; has values that are not numbers at frame %3</source>
        <translation>%1: 関節「%2」のフレーム %3 に数値でない値があります</translation>
    </message>
</context>
<context>
    <name>AssimpPrecheck</name>
    <message>
        <source>%1: the glTF binary header is cut short</source>
        <translation>%1: glTF バイナリのヘッダーが途中で切れています</translation>
    </message>
    <message>
        <source>%1: glTF binary version %2 is not one of 1 and 2</source>
        <translation>%1: glTF バイナリのバージョン %2 は 1 でも 2 でもありません</translation>
    </message>
    <message>
        <source>%1: the glTF binary claims %L2 bytes but the file has %L3</source>
        <translation>%1: glTF バイナリは %L2 バイトあるとしていますが、ファイルは %L3 バイトです</translation>
    </message>
    <message>
        <source>%1: a glTF binary chunk header is cut short</source>
        <translation>%1: glTF バイナリのチャンクヘッダーが途中で切れています</translation>
    </message>
    <message>
        <source>%1: a glTF binary chunk claims %L2 bytes but only %L3 follow it</source>
        <translation>%1: glTF バイナリのチャンクは %L2 バイトあるとしていますが、後には %L3 バイトしかありません</translation>
    </message>
    <message>
        <source>%1: the glTF JSON is not valid at byte %L2: %3</source>
        <translation>%1: glTF の JSON が %L2 バイト目で正しくありません: %3</translation>
    </message>
    <message>
        <source>%1: skin %2 has no inverse bind matrices, which assimp 5.2.5 cannot read; export the file with them (Blender: glTF 2.0 export does)</source>
        <translation>%1: スキン %2 に逆バインド行列がありません。assimp 5.2.5 はこれを読めません。逆バインド行列付きで書き出してください (Blender の glTF 2.0 書き出しは付けます)</translation>
    </message>
    <message>
        <source>%1: this is not %2 (its content does not say so)</source>
        <translation>%1: %2ではありません (内容がその形式になっていません)</translation>
    </message>
    <message>
        <source>a binary glTF file</source>
        <translation>glTF バイナリファイル</translation>
    </message>
    <message>
        <source>a glTF file</source>
        <translation>glTF ファイル</translation>
    </message>
    <message>
        <source>an FBX file</source>
        <translation>FBX ファイル</translation>
    </message>
    <message>
        <source>a Collada file</source>
        <translation>Collada ファイル</translation>
    </message>
    <message>
        <source>%1: its structure nests more than %L2 levels deep, far deeper than any skeleton; assimp 5.2.5 would crash reading it</source>
        <translation>%1: 構造の入れ子が %L2 段を超えています。どのスケルトンよりもはるかに深く、assimp 5.2.5 は読み込み中にクラッシュします</translation>
    </message>
    <message>
        <source>%1: buffer %L2 would be read from %3, outside the file&apos;s folder; refused</source>
        <translation>%1: バッファ %L2 はファイルのフォルダーの外 (%3) から読み込まれるため、拒否しました</translation>
    </message>
    <message>
        <source>%1: image %L2 would be read from %3, outside the file&apos;s folder; refused</source>
        <translation>%1: 画像 %L2 はファイルのフォルダーの外 (%3) から読み込まれるため、拒否しました</translation>
    </message>
    <message>
        <source>%1: its nodes instance one another round a circle; assimp 5.2.5 would crash reading it</source>
        <translation>%1: ノードが互いを循環してインスタンス化しています。assimp 5.2.5 は読み込むとクラッシュします</translation>
    </message>
</context>
<context>
    <name>AutoComposer</name>
    <message>
        <source>result for motion %1, which the database does not hold</source>
        <translation>データベースにないモーション %1 の結果です</translation>
    </message>
    <message>
        <source>the search found nothing</source>
        <translation>検索結果がありません</translation>
    </message>
    <message>
        <source>segment %1 has no clip to use: %2</source>
        <translation>セグメント %1 に使えるクリップがありません: %2</translation>
    </message>
    <message>
        <source>nothing to compose: the sketch has no segments</source>
        <translation>合成するものがありません: スケッチにセグメントがありません</translation>
    </message>
    <message>
        <source>no way to read the clips (no loader)</source>
        <translation>クリップを読み込む手段がありません (ローダーなし)</translation>
    </message>
    <message>
        <source>segment 1 has no clip to use: %1</source>
        <translation>セグメント 1 に使えるクリップがありません: %1</translation>
    </message>
    <message>
        <source>the segments&apos; clips could not be put on one skeleton</source>
        <translation>セグメントのクリップを一つのスケルトンにまとめられませんでした</translation>
    </message>
</context>
<context>
    <name>BvhReader</name>
    <message>
        <source>%1, line %2: %3</source>
        <translation>%1、%2 行目: %3</translation>
    </message>
    <message>
        <source>the file ends too early</source>
        <translation>ファイルが途中で終わっています</translation>
    </message>
    <message>
        <source>expected &quot;%1&quot;, found &quot;%2&quot;</source>
        <translation>&quot;%1&quot; が必要ですが、&quot;%2&quot; があります</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a number</source>
        <translation>&quot;%1&quot; は数値ではありません</translation>
    </message>
    <message>
        <source>a value is not finite (NaN or infinity)</source>
        <translation>不正な数値 (NaN または無限大) があります</translation>
    </message>
    <message>
        <source>expected a whole number</source>
        <translation>整数が必要です</translation>
    </message>
    <message>
        <source>more than %1 joints</source>
        <translation>関節が %1 個を超えています</translation>
    </message>
    <message>
        <source>joints nested more than %1 deep</source>
        <translation>関節の入れ子が %1 段を超えています</translation>
    </message>
    <message>
        <source>joint &quot;%1&quot; has %2 channels</source>
        <translation>関節「%1」のチャンネル数 %2 は不正です</translation>
    </message>
    <message>
        <source>unknown channel &quot;%1&quot;</source>
        <translation>不明なチャンネル &quot;%1&quot;</translation>
    </message>
    <message>
        <source>the root has no CHANNELS</source>
        <translation>ルートに CHANNELS がありません</translation>
    </message>
    <message>
        <source>the hierarchy ends too early</source>
        <translation>階層 (HIERARCHY) が途中で終わっています</translation>
    </message>
    <message>
        <source>unexpected &quot;%1&quot; in joint &quot;%2&quot;</source>
        <translation>関節「%2」に予期しない &quot;%1&quot; があります</translation>
    </message>
    <message>
        <source>not a BVH file: %1</source>
        <translation>BVH ファイルではありません: %1</translation>
    </message>
    <message>
        <source>files with several ROOT skeletons are not supported</source>
        <translation>ROOT スケルトンが複数あるファイルには対応していません</translation>
    </message>
    <message>
        <source>expected MOTION after the hierarchy</source>
        <translation>階層の後に MOTION が必要です</translation>
    </message>
    <message>
        <source>the motion has no frames</source>
        <translation>モーションにフレームがありません</translation>
    </message>
    <message>
        <source>%1 frames of %2 s would last %3 hours</source>
        <translation>フレーム時間 %2 秒で %1 フレームだと %3 時間になります</translation>
    </message>
    <message>
        <source>the header declares %1 frames but the file is too short for them</source>
        <translation>ヘッダーでは %1 フレームと宣言されていますが、ファイルにはその分のデータがありません</translation>
    </message>
    <message>
        <source>frame %1 of %2: %3</source>
        <translation>フレーム %1 / %2: %3</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: larger than 2 GB</source>
        <translation>%1: 2 GB を超えています</translation>
    </message>
    <message>
        <source>frame time %1 s is not usable (from 0.0001 to 10 s)</source>
        <translation>フレーム時間 %1 秒は使用できません (0.0001〜10 秒)</translation>
    </message>
</context>
<context>
    <name>BvhWriter</name>
    <message>
        <source>nothing to write: the motion is empty</source>
        <translation>書き出すものがありません: モーションが空です</translation>
    </message>
    <message>
        <source>BVH holds one skeleton; this motion has several roots</source>
        <translation>BVH に格納できるスケルトンは 1 つだけですが、このモーションにはルートが複数あります</translation>
    </message>
</context>
<context>
    <name>Catalog</name>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1 is damaged</source>
        <translation>%1 は壊れています</translation>
    </message>
    <message>
        <source>%1 is not a MotionSketch catalog</source>
        <translation>%1 は MotionSketch のカタログではありません</translation>
    </message>
    <message>
        <source>%1 is a catalog of another version: index the folder again</source>
        <translation>%1 は別のバージョンのカタログです。フォルダーのインデックスを作成し直してください</translation>
    </message>
    <message>
        <source>%1 was indexed by a newer MotionSketch</source>
        <translation>%1 は新しいバージョンの MotionSketch でインデックスが作成されています</translation>
    </message>
    <message>
        <source>cannot replace %1</source>
        <translation>%1 を置き換えられません</translation>
    </message>
</context>
<context>
    <name>Character</name>
    <message>
        <source>%1 cannot be the character: it is %2</source>
        <translation>%1 はキャラクターにできません: %2</translation>
    </message>
    <message>
        <source>%1 has no frame %2 to take as its reference pose (it has %3, counted from 0)</source>
        <translation>%1 には基準ポーズにするフレーム %2 がありません (フレーム数 %3、0 始まり)</translation>
    </message>
</context>
<context>
    <name>Cli</name>
    <message>
        <source>%1: cannot write this format (use %2)</source>
        <translation>%1: この形式では書き出せません (%2 を使ってください)</translation>
    </message>
    <message>
        <source>unknown command &quot;%1&quot; (see --help)</source>
        <translation>不明なコマンド &quot;%1&quot; (--help を参照)</translation>
    </message>
    <message>
        <source>segment %1: %2%3, result %4, cost %5, matched frames %6-%7, plays %8-%9
</source>
        <translation>セグメント %1: %2%3、結果 %4、コスト %5、一致フレーム %6-%7、再生 %8-%9
</translation>
    </message>
    <message>
        <source>  then a blend of %1 frames%2: largest jump %3 (the clips&apos; own largest step %4, a hard cut&apos;s %5), foot sliding %6 per frame
</source>
        <translation>  続いて %1 フレームのブレンド%2: 最大の飛び %3 (クリップ自体のフレーム間の最大変化 %4、単純なカットなら %5)、足の滑り 1 フレームあたり %6
</translation>
    </message>
    <message>
        <source> (not continuous)</source>
        <translation> (連続していません)</translation>
    </message>
    <message>
        <source>an option is missing its value</source>
        <translation>オプションに値がありません</translation>
    </message>
    <message>
        <source>--top takes a positive number</source>
        <translation>--top には正の数を指定してください</translation>
    </message>
    <message>
        <source>wrote %1: %2 frames at %3 fps (search %4 ms, composition %5 ms)
</source>
        <translation>%1 を書き出しました: %2 フレーム、%3 fps (検索 %4 ms、合成 %5 ms)
</translation>
    </message>
    <message>
        <source>--take counts from 1</source>
        <translation>--take は 1 から数えます</translation>
    </message>
    <message>
        <source>convert takes IN and OUT</source>
        <translation>convert には IN と OUT を指定してください</translation>
    </message>
    <message>
        <source>%1 holds %2 takes</source>
        <translation>%1 にはテイクが %2 個あります</translation>
    </message>
    <message>
        <source>wrote %1: %2 frames at %3 fps, %4 joints</source>
        <translation>%1 を書き出しました: %2 フレーム、%3 fps、関節 %4 個</translation>
    </message>
    <message>
        <source>usage: demo-library DIR</source>
        <translation>使い方: demo-library DIR</translation>
    </message>
    <message>
        <source>%1 demo clips written to %2</source>
        <translation>デモクリップ %1 個を %2 に書き出しました</translation>
    </message>
    <message>
        <source>%1 needs a value</source>
        <translation>%1 には値が必要です</translation>
    </message>
    <message>
        <source>usage: index --db DIR [--catalog FILE] [--label-pattern RE] [--threads N]</source>
        <translation>使い方: index --db DIR [--catalog FILE] [--label-pattern RE] [--threads N]</translation>
    </message>
    <message>
        <source>indexing %1/%2 (%3%) %4</source>
        <translation>インデックス作成中 %1/%2 (%3%) %4</translation>
    </message>
    <message>
        <source>%1 files (%2 read, %3 unchanged, %4 removed), %5 motions, %6 keyframes (%7 per motion), %8 failed, %9 s
</source>
        <translation>ファイル %1 個 (読み込み %2、変更なし %3、削除 %4)、モーション %5 個、キーフレーム %6 個 (モーションあたり %7)、失敗 %8、%9 秒
</translation>
    </message>
    <message>
        <source>info takes one FILE</source>
        <translation>info には FILE を 1 つ指定してください</translation>
    </message>
    <message>
        <source>usage: recognize --sketch FILE [--db DIR] (3D hypotheses need a database)</source>
        <translation>使い方: recognize --sketch FILE [--db DIR] (3D の仮説にはデータベースが必要です)</translation>
    </message>
    <message>
        <source>give --db DIR for 3D hypotheses</source>
        <translation>3D の仮説には --db DIR を指定してください</translation>
    </message>
    <message>
        <source>keyframe %1: </source>
        <translation>キーフレーム %1: </translation>
    </message>
    <message>
        <source>not recognised: %1
</source>
        <translation>認識できません: %1
</translation>
    </message>
    <message>
        <source>stick figure (confidence %1), %2 3D readings
</source>
        <translation>棒人間 (信頼度 %1)、3D の読み取り %2 通り
</translation>
    </message>
    <message>
        <source>guessed: %1
</source>
        <translation>推定: %1
</translation>
    </message>
    <message>
        <source>%1 ms to recognise and %2 ms to lift per keyframe
</source>
        <translation>キーフレームあたり: 認識 %1 ms、3D 化 %2 ms
</translation>
    </message>
    <message>
        <source>usage: search --db DIR (--sketch FILE | --example FILE --frames a,b,c[/d,e]) [--top K] [--spans N] [--exclude PATH] [--catalog FILE]</source>
        <translation>使い方: search --db DIR (--sketch FILE | --example FILE --frames a,b,c[/d,e]) [--top K] [--spans N] [--exclude PATH] [--catalog FILE]</translation>
    </message>
    <message>
        <source>--spans takes a positive number</source>
        <translation>--spans には正の数を指定してください</translation>
    </message>
    <message>
        <source>--frames takes frame numbers like 10,40,80 (and / between segments)</source>
        <translation>--frames には 10,40,80 のようにフレーム番号を指定してください (セグメントの区切りは /)</translation>
    </message>
    <message>
        <source>segment %1:
</source>
        <translation>セグメント %1:
</translation>
    </message>
    <message>
        <source>%1 motions searched in %2 ms
</source>
        <translation>モーション %1 個を %2 ms で検索しました
</translation>
    </message>
    <message>
        <source>the index of %1 holds no poses to read sketches with; run index again</source>
        <translation>%1 のインデックスにはスケッチを読み取るためのポーズがありません。index をもう一度実行してください</translation>
    </message>
    <message>
        <source>keyframe %1 left out: %2
</source>
        <translation>キーフレーム %1 を除外: %2
</translation>
    </message>
    <message>
        <source>%1: %2 joints, %3 frames at %4 fps (%5 s)
</source>
        <translation>%1: 関節 %2 個、%3 フレーム、%4 fps (%5 秒)
</translation>
    </message>
    <message>
        <source>  humanoid (by %1):</source>
        <translation>  人型 (%1 で対応付け):</translation>
    </message>
    <message>
        <source>--transition-weight takes a number from 0 to 100 (got &quot;%1&quot;)</source>
        <translation>--transition-weight には 0 から 100 までの数値を指定してください (指定値: &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>--margin takes seconds from 0 to 60 (got &quot;%1&quot;)</source>
        <translation>--margin には 0 から 60 までの秒数を指定してください (指定値: &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>--rig %1: %2</source>
        <translation>--rig %1: %2</translation>
    </message>
    <message>
        <source>--take needs a value</source>
        <translation>--take には値が必要です</translation>
    </message>
    <message>
        <source>--frames takes a range FIRST-LAST or FIRST- (got &quot;%1&quot;)</source>
        <translation>--frames には範囲 FIRST-LAST か FIRST- を指定してください (指定値: &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>--up takes y or z (got &quot;%1&quot;)</source>
        <translation>--up には y か z を指定してください (指定値: &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>--root takes keep, origin or in-place (got &quot;%1&quot;)</source>
        <translation>--root には keep、origin、in-place のいずれかを指定してください (指定値: &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>--root-bone goes with --root in-place</source>
        <translation>--root-bone は --root in-place と併用してください</translation>
    </message>
    <message>
        <source>--out needs a value</source>
        <translation>--out には値が必要です</translation>
    </message>
    <message>
        <source>usage: export PROJECT.msproj --out OUT.(bvh|fbx|glb) [--rig CHARACTER] [--fps N] [--frames FIRST-LAST] [--units cm|m] [--up y|z] [--root keep|origin|in-place [--root-bone]]</source>
        <translation>使い方: export PROJECT.msproj --out OUT.(bvh|fbx|glb) [--rig CHARACTER] [--fps N] [--frames FIRST-LAST] [--units cm|m] [--up y|z] [--root keep|origin|in-place [--root-bone]]</translation>
    </message>
    <message>
        <source>export takes PROJECT.msproj and --out OUT (and the export options)</source>
        <translation>export には PROJECT.msproj と --out OUT を指定してください (書き出しオプションも指定できます)</translation>
    </message>
    <message>
        <source>%1: its database folder %2 is not there</source>
        <translation>%1: データベースのフォルダー %2 がありません</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>  %1 m tall (lengths in %2)
</source>
        <translation>  身長 %1 m (長さの単位 %2)
</translation>
    </message>
    <message>
        <source>  %1 m tall (lengths in %2, by its size)
</source>
        <translation>  身長 %1 m (長さの単位 %2、体の大きさから判断)
</translation>
    </message>
    <message>
        <source>--units takes cm, m or as-is (got &quot;%1&quot;)</source>
        <translation>--units には cm、m、as-is のいずれかを指定してください (指定値: &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>warning: --units has no effect on glTF, which is always in metres</source>
        <translation>警告: glTF は常にメートル単位のため、--units は無視されます</translation>
    </message>
    <message>
        <source>warning: --up z has no effect on %1 (only FBX declares its up axis)</source>
        <translation>警告: %1 では --up z は無視されます (上方向の軸を宣言できるのは FBX だけです)</translation>
    </message>
    <message>
        <source>--rig-frame takes a frame of the rig file, from 0 (got &quot;%1&quot;)</source>
        <translation>--rig-frame にはリグファイルのフレーム番号を 0 始まりで指定してください (指定値: &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>  reference pose: %1
</source>
        <translation>  基準ポーズ: %1
</translation>
    </message>
    <message>
        <source>%1 is the file being converted: write the result elsewhere</source>
        <translation>%1 は変換元のファイルです。結果は別の場所に書き出してください</translation>
    </message>
    <message>
        <source>%1 is a clip of the motion database: write the composition elsewhere</source>
        <translation>%1 はモーションデータベースのクリップです。合成結果は別の場所に書き出してください</translation>
    </message>
    <message>
        <source>warning: the index of %1 is unfinished (an index run was stopped): results come from the part indexed; run index again</source>
        <translation>警告: %1 のインデックスは未完了です (インデックス作成が中断されました)。結果はインデックス済みの部分だけから得られます。もう一度 index を実行してください</translation>
    </message>
    <message>
        <source>warning: --exclude %1 matches no clip of the database</source>
        <translation>警告: --exclude %1 はデータベースのどのクリップにも一致しません</translation>
    </message>
    <message>
        <source>%1 is a clip of the project&apos;s motion database: write the motion elsewhere</source>
        <translation>%1 はプロジェクトのモーションデータベースのクリップです。モーションは別の場所に書き出してください</translation>
    </message>
    <message>
        <source>--fps takes a frame rate from 1 to 1000 (got &quot;%1&quot;)</source>
        <translation>--fps には 1 から 1000 までのフレームレートを指定してください (指定値: &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>%1: the sketch has no keyframes to read</source>
        <translation>%1: スケッチに読み取るキーフレームがありません</translation>
    </message>
    <message>
        <source>--follow-drawing takes a number from 0 to 1 (got &quot;%1&quot;)</source>
        <translation>--follow-drawing には 0 から 1 までの数値を指定してください (指定値: &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>  --rig CHARACTER        put the motion on this rig (FBX, glTF, BVH, DAE)
  --rig-frame N          the rig&apos;s frame that is its reference pose (else
                         its first frame or rest pose: the T- or A-pose)
  --fps N                resample to this frame rate
  --frames FIRST-LAST    write these frames only
  --units cm|m|as-is     length unit (BVH, FBX; glTF is in metres)
  --up y|z               up axis (FBX)
  --root keep|origin|in-place
                         the root as captured, starting at the origin, or
                         in place
  --root-bone            with --root in-place: keep the travel on a root
                         joint
</source>
        <translation>  --rig CHARACTER        モーションをこのリグに載せる (FBX、glTF、BVH、DAE)
  --rig-frame N          リグの基準ポーズとするフレーム (指定しなければ
                         最初のフレームかレストポーズ、つまり T/A ポーズ)
  --fps N                このフレームレートにリサンプル
  --frames FIRST-LAST    この範囲のフレームだけを書き出す
  --units cm|m|as-is     長さの単位 (BVH、FBX。glTF は常にメートル)
  --up y|z               上方向の軸 (FBX)
  --root keep|origin|in-place
                         ルートを収録のまま (keep)、原点から開始 (origin)、
                         またはその場 (in-place)
  --root-bone            --root in-place と併用: 移動量を
                         ルートボーンに残す
</translation>
    </message>
    <message>
        <source>usage: motionsketch-cli [--json] COMMAND ...

commands:
  info FILE              skeleton, frames, frame rate, humanoid mapping
  convert IN OUT [--take N] [export options]
                         convert between motion formats (BVH, FBX, GLB)
  index --db DIR [--catalog FILE] [--label-pattern RE] [--threads N]
                         scan DIR for motions, build or update its index
  search --db DIR --sketch FILE [search options]
                         rank clips for each segment of a sketch
  search --db DIR --example FILE --frames a,b,c [search options]
                         rank clips by example poses
  recognize --sketch FILE [--db DIR]
                         stick figures and 3D readings per keyframe
  compose --db DIR --sketch FILE --out OUT.(bvh|fbx|glb) [compose options]
                         a new motion from the sketch: a clip per segment,
                         blended one into the next
  export PROJECT.msproj --out OUT [export options]
                         a saved project&apos;s composition as edited, with its
                         character and export options
  demo-library DIR       write the built-in demo motions (BVH, labelled) to DIR

options:
  --json                 answer in JSON on stdout
  --version              print the version
  --help                 print this help

search options:
  --top K                clips ranked per segment (default 10)
  --spans N              matching spans listed per clip (default 1)
  --exclude PATH         leave a database file out (may be repeated)
  --catalog FILE         the index to use, if not the folder&apos;s own

compose options (and --top, default 5, --exclude, --catalog):
  --transition-weight W  how much smooth junctions count against search
                         cost (default 1)
  --margin SECONDS       matched spans widened by this for blending
                         (default 0.5)
  --whole-actions on|off
                         widen each clip further, up to a second, to where a
                         step or gesture begins and ends (default on)
  --follow-drawing F     bend each keyframe&apos;s pose towards its drawing, from
                         0 (as captured) to 1 (default)
  --follow-timing on|off
                         play the keyframes at their sketched times (default
                         on)
  --project OUT.msproj   also save the composition as a project

export options (convert, compose, export):
</source>
        <translation>使い方: motionsketch-cli [--json] コマンド ...

コマンド:
  info FILE              スケルトン、フレーム数、フレームレート、人型への対応付け
  convert IN OUT [--take N] [書き出しオプション]
                         モーション形式の変換 (BVH、FBX、GLB)
  index --db DIR [--catalog FILE] [--label-pattern RE] [--threads N]
                         DIR のモーションを走査し、インデックスを作成・更新
  search --db DIR --sketch FILE [検索オプション]
                         スケッチの各セグメントに合うクリップを順位付け
  search --db DIR --example FILE --frames a,b,c [検索オプション]
                         例のポーズでクリップを順位付け
  recognize --sketch FILE [--db DIR]
                         キーフレームごとの棒人間と 3D の読み取り
  compose --db DIR --sketch FILE --out OUT.(bvh|fbx|glb) [合成オプション]
                         スケッチから新しいモーションを生成: セグメントごとの
                         クリップをブレンドでつなぐ
  export PROJECT.msproj --out OUT [書き出しオプション]
                         保存したプロジェクトの合成を、編集したとおりに
                         そのキャラクターと書き出しオプションで書き出す
  demo-library DIR       内蔵のデモモーション (BVH、ラベル付き) を DIR に書き出す

オプション:
  --json                 結果を JSON で標準出力に出す
  --version              バージョンを表示
  --help                 このヘルプを表示

検索オプション:
  --top K                セグメントごとに順位付けるクリップ数 (既定 10)
  --spans N              クリップごとに挙げる一致区間の数 (既定 1)
  --exclude PATH         データベースのファイルを除外 (複数回指定可)
  --catalog FILE         使用するインデックス (フォルダー内のもの以外の場合)

合成オプション (--top (既定 5)、--exclude、--catalog も使用可):
  --transition-weight W  つなぎ目の滑らかさを検索コストに対してどれだけ
                         重視するか (既定 1)
  --margin SECONDS       ブレンド用に一致区間を前後に広げる秒数
                         (既定 0.5)
  --whole-actions on|off
                         各クリップをさらに最大 1 秒、一歩や身ぶりの
                         始まりと終わりまで広げる (既定 on)
  --follow-drawing F     各キーフレームのポーズを絵に近づける度合い。
                         0 (収録のまま) から 1 (既定)
  --follow-timing on|off
                         キーフレームをスケッチで指定した時刻に再生する
                         (既定 on)
  --project OUT.msproj   合成をプロジェクトとしても保存

書き出しオプション (convert、compose、export):
</translation>
    </message>
    <message>
        <source>usage: compose --db DIR --sketch FILE --out OUT.(bvh|fbx|glb) [--top K] [--transition-weight W] [--margin SECONDS] [--whole-actions on|off] [--follow-timing on|off] [--follow-drawing 0..1] [--exclude PATH] [--catalog FILE] [--project OUT.msproj] [--rig CHARACTER] [--fps N] [--frames FIRST-LAST] [--units cm|m] [--up y|z] [--root keep|origin|in-place [--root-bone]]</source>
        <translation>使い方: compose --db DIR --sketch FILE --out OUT.(bvh|fbx|glb) [--top K] [--transition-weight W] [--margin SECONDS] [--whole-actions on|off] [--follow-timing on|off] [--follow-drawing 0..1] [--exclude PATH] [--catalog FILE] [--project OUT.msproj] [--rig CHARACTER] [--fps N] [--frames FIRST-LAST] [--units cm|m] [--up y|z] [--root keep|origin|in-place [--root-bone]]</translation>
    </message>
    <message>
        <source>hint: no clip has a label; the file names suggest --label-pattern &apos;%1&apos;</source>
        <translation>ヒント: ラベルの付いたクリップがありません。ファイル名からは --label-pattern &apos;%1&apos; が考えられます</translation>
    </message>
    <message>
        <source>%1 takes on or off (got &quot;%2&quot;)</source>
        <translation>%1 には on か off を指定してください (指定値: &quot;%2&quot;)</translation>
    </message>
    <message>
        <source>partial figure: %1
</source>
        <translation>部分的な棒人間: %1
</translation>
    </message>
    <message>
        <source>the sketch&apos;s path says where the motion goes: it is not moved to the origin</source>
        <translation>スケッチの経路がモーションの行き先を決めるため、原点へは移動しません</translation>
    </message>
</context>
<context>
    <name>DemoLibrary</name>
    <message>
        <source>cannot create the folder %1</source>
        <translation>フォルダー %1 を作成できません</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>%1 に書き込めません</translation>
    </message>
</context>
<context>
    <name>ExportOptions</name>
    <message>
        <source>export options: fps %1 is not a frame rate</source>
        <translation>書き出しオプション: fps %1 はフレームレートではありません</translation>
    </message>
    <message>
        <source>export options: frames %1-%2 are no range</source>
        <translation>書き出しオプション: フレーム %1-%2 は正しい範囲ではありません</translation>
    </message>
    <message>
        <source>export options: unknown units, up axis or root motion</source>
        <translation>書き出しオプション: 単位、上方向の軸、ルートモーションのいずれかが不明です</translation>
    </message>
    <message>
        <source>the motion has no frames to write</source>
        <translation>書き出すフレームがありません</translation>
    </message>
    <message>
        <source>frames %1-%2 are outside the motion&apos;s 0-%3</source>
        <translation>フレーム %1-%2 がモーションの範囲 0-%3 の外です</translation>
    </message>
    <message>
        <source>a frame rate of %1 is outside %2 to %3 fps</source>
        <translation>フレームレート %1 は %2 から %3 fps の範囲外です</translation>
    </message>
</context>
<context>
    <name>FolderIndexing</name>
    <message>
        <source>Indexing %1…</source>
        <translation>%1 のインデックスを作成中…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
</context>
<context>
    <name>GltfExporter</name>
    <message>
        <source>nothing to write: the motion is empty</source>
        <translation>書き出すものがありません: モーションが空です</translation>
    </message>
    <message>
        <source>assimp gave no buffer to write</source>
        <translation>assimp が書き出すバッファを返しませんでした</translation>
    </message>
    <message>
        <source>assimp gave %1 buffers, not one</source>
        <translation>assimp がバッファを 1 つではなく %1 個返しました</translation>
    </message>
    <message>
        <source>assimp wrote no binary glTF</source>
        <translation>assimp がバイナリ glTF を書き出しませんでした</translation>
    </message>
</context>
<context>
    <name>GraphCommand</name>
    <message>
        <source>Clip</source>
        <translation>クリップ</translation>
    </message>
    <message>
        <source>Cut</source>
        <translation>カット</translation>
    </message>
    <message>
        <source>Blend</source>
        <translation>ブレンド</translation>
    </message>
    <message>
        <source>Concatenate</source>
        <translation>連結</translation>
    </message>
    <message>
        <source>Mirror</source>
        <translation>ミラー</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Output</source>
        <translation>出力</translation>
    </message>
    <message>
        <source>Add %1 node</source>
        <translation>%1 ノードを追加</translation>
    </message>
    <message>
        <source>Delete connection</source>
        <translation>接続を削除</translation>
    </message>
    <message>
        <source>Delete nodes</source>
        <translation>ノードを削除</translation>
    </message>
    <message>
        <source>Delete %1 node</source>
        <translation>%1 ノードを削除</translation>
    </message>
    <message>
        <source>Move node</source>
        <translation>ノードを移動</translation>
    </message>
    <message>
        <source>Move nodes</source>
        <translation>ノードを移動</translation>
    </message>
    <message>
        <source>Set %1</source>
        <translation>%1 を設定</translation>
    </message>
    <message>
        <source>Set %1 of %2 node %3</source>
        <translation>%2 ノード %3 の %1 を設定</translation>
    </message>
    <message>
        <source>Connect nodes</source>
        <translation>ノードを接続</translation>
    </message>
    <message>
        <source>Disconnect nodes</source>
        <translation>ノードの接続を解除</translation>
    </message>
    <message>
        <source>Clip file</source>
        <translation>クリップファイル</translation>
    </message>
    <message>
        <source>Take</source>
        <translation>テイク</translation>
    </message>
    <message>
        <source>In frame</source>
        <translation>開始フレーム</translation>
    </message>
    <message>
        <source>Out frame</source>
        <translation>終了フレーム</translation>
    </message>
    <message>
        <source>First frame</source>
        <translation>最初のフレーム</translation>
    </message>
    <message>
        <source>Last frame</source>
        <translation>最後のフレーム</translation>
    </message>
    <message>
        <source>Blend length</source>
        <translation>ブレンドの長さ</translation>
    </message>
    <message>
        <source>Inputs</source>
        <translation>入力</translation>
    </message>
    <message>
        <source>Blend lengths</source>
        <translation>ブレンドの長さ</translation>
    </message>
    <message>
        <source>Speed factor</source>
        <translation>速度の倍率</translation>
    </message>
    <message>
        <source>Warp</source>
        <translation>ワープ</translation>
    </message>
    <message>
        <source>Keyframe poses (clip frames)</source>
        <translation>キーフレームのポーズ (クリップのフレーム)</translation>
    </message>
    <message>
        <source>Keyframe times (frames)</source>
        <translation>キーフレームの時刻 (フレーム)</translation>
    </message>
    <message>
        <source>Follow timing (1 on, 0 off)</source>
        <translation>タイミングに追従 (1 オン、0 オフ)</translation>
    </message>
    <message>
        <source>Frames before the first key</source>
        <translation>最初のキーより前のフレーム数</translation>
    </message>
    <message>
        <source>Follow drawing</source>
        <translation>絵に追従</translation>
    </message>
    <message>
        <source>Drawn poses</source>
        <translation>描いたポーズ</translation>
    </message>
    <message>
        <source>Sketch keyframes (from 0)</source>
        <translation>スケッチのキーフレーム (0 始まり)</translation>
    </message>
    <message>
        <source>Route</source>
        <translation>ルート</translation>
    </message>
    <message>
        <source>Pinned keyframes (from 0)</source>
        <translation>固定したキーフレーム(0 から)</translation>
    </message>
    <message>
        <source>Route on the floor</source>
        <translation>床上のルート</translation>
    </message>
    <message>
        <source>Pins along the route</source>
        <translation>ルート上のピン位置</translation>
    </message>
    <message>
        <source>Walk on to the end (1 on, 0 off)</source>
        <translation>終わりまで歩き続ける(1 オン、0 オフ)</translation>
    </message>
</context>
<context>
    <name>HumanoidMap</name>
    <message>
        <source>no joint for %1</source>
        <translation>%1 に当たる関節がありません</translation>
    </message>
    <message>
        <source>%1 (%2) is not below %3 (%4)</source>
        <translation>%1 (%2) が %3 (%4) より下にありません</translation>
    </message>
    <message>
        <source>left and right limbs are the same joints</source>
        <translation>左右の手足が同じ関節になっています</translation>
    </message>
    <message>
        <source>not a humanoid: %1</source>
        <translation>人型ではありません: %1</translation>
    </message>
    <message>
        <source>a humanoid map names %1 joints, not %2</source>
        <translation>人型マップで指定された関節は %1 個です (%2 個必要です)</translation>
    </message>
    <message>
        <source>the skeleton has no joint &quot;%1&quot;</source>
        <translation>スケルトンに関節「%1」がありません</translation>
    </message>
    <message>
        <source>%1 joints are too few for a body</source>
        <translation>関節 %1 個では体を構成できません</translation>
    </message>
    <message>
        <source>every joint sits at the same place</source>
        <translation>すべての関節が同じ位置にあります</translation>
    </message>
    <message>
        <source>%1 long limbs meet at &quot;%2&quot;</source>
        <translation>長い手足 %1 本が「%2」に集まっています</translation>
    </message>
    <message>
        <source>no pelvis with two legs below a chest with two arms and a head</source>
        <translation>両腕と頭のある胸の下に、両脚のある骨盤が見つかりません</translation>
    </message>
    <message>
        <source>a limb has fewer than two bones</source>
        <translation>ボーンが 2 本未満の手足があります</translation>
    </message>
</context>
<context>
    <name>HumanoidMapFile</name>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: not JSON (%2)</source>
        <translation>%1: JSON ではありません (%2)</translation>
    </message>
    <message>
        <source>%1: not a humanoid map (no &quot;format&quot;: &quot;%2&quot; and &quot;joints&quot;)</source>
        <translation>%1: 人型マップのファイルではありません (&quot;format&quot;: &quot;%2&quot; と &quot;joints&quot; がありません)</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not one of the body&apos;s joints (Head, Neck, Pelvis, LeftShoulder, ... RightAnkle)</source>
        <translation>%1: 「%2」は体の関節 (Head、Neck、Pelvis、LeftShoulder … RightAnkle) のどれでもありません</translation>
    </message>
    <message>
        <source>%1: %2 is not given a joint name</source>
        <translation>%1: %2 に関節名が指定されていません</translation>
    </message>
    <message>
        <source>%1: no joint for %2, and the rig does not say</source>
        <translation>%1: %2 の関節が指定されておらず、リグからもわかりません</translation>
    </message>
</context>
<context>
    <name>MotionCut</name>
    <message>
        <source>the motion</source>
        <translation>モーション</translation>
    </message>
    <message>
        <source>cannot cut %1: it has no frames</source>
        <translation>%1 をカットできません: フレームがありません</translation>
    </message>
    <message>
        <source>cannot cut frames %1 to %2 of %3: it has frames 0 to %4</source>
        <translation>%3 のフレーム %1 から %2 をカットできません: フレームは 0 から %4 までです</translation>
    </message>
</context>
<context>
    <name>MotionDatabase</name>
    <message>
        <source>%1 is not indexed yet (no %2)</source>
        <translation>%1 はまだインデックスが作成されていません (%2 がありません)</translation>
    </message>
    <message>
        <source>cannot make the folder %1 for the catalog</source>
        <translation>カタログ用のフォルダー %1 を作成できません</translation>
    </message>
</context>
<context>
    <name>MotionFile</name>
    <message>
        <source>%1: no such file</source>
        <translation>%1: ファイルがありません</translation>
    </message>
    <message>
        <source>%1: not a file</source>
        <translation>%1: ファイルではありません</translation>
    </message>
    <message>
        <source>%1: no .asf skeleton file found beside it</source>
        <translation>%1: 同じ場所に .asf スケルトンファイルが見つかりません</translation>
    </message>
    <message>
        <source>%1 is a skeleton without motion: open one of its .amc files</source>
        <translation>%1 はモーションのないスケルトンです。対応する .amc ファイルを開いてください</translation>
    </message>
    <message>
        <source>%1: cannot write .%2 files (use %3)</source>
        <translation>%1: .%2 ファイルは書き出せません (%3 を使ってください)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>MotionGraph</name>
    <message>
        <source>%1 has no take %2 (it holds %3)</source>
        <translation>%1 にテイク %2 はありません (テイク数 %3)</translation>
    </message>
    <message>
        <source>graph: %1</source>
        <translation>グラフ: %1</translation>
    </message>
    <message>
        <source>not a motionsketch-graph</source>
        <translation>motionsketch-graph ではありません</translation>
    </message>
    <message>
        <source>version %1 is not one this program reads</source>
        <translation>バージョン %1 はこのプログラムでは読めません</translation>
    </message>
    <message>
        <source>&quot;nodes&quot; and &quot;edges&quot; must be lists</source>
        <translation>&quot;nodes&quot; と &quot;edges&quot; はリストでなければなりません</translation>
    </message>
    <message>
        <source>%1 nodes and %2 edges are more than a graph can hold</source>
        <translation>ノード %1 個とエッジ %2 本は、グラフに収まる量を超えています</translation>
    </message>
    <message>
        <source>node %1 in the list</source>
        <translation>リスト中のノード %1</translation>
    </message>
    <message>
        <source>%1 has no positive whole &quot;id&quot;</source>
        <translation>%1 に正の整数の &quot;id&quot; がありません</translation>
    </message>
    <message>
        <source>node %1 is of no known kind (&quot;%2&quot;)</source>
        <translation>ノード %1 の種類が不明です (&quot;%2&quot;)</translation>
    </message>
    <message>
        <source>node %1: &quot;x&quot; and &quot;y&quot; must be numbers</source>
        <translation>ノード %1: &quot;x&quot; と &quot;y&quot; は数値でなければなりません</translation>
    </message>
    <message>
        <source>node %1: &quot;parameters&quot; must be an object</source>
        <translation>ノード %1: &quot;parameters&quot; はオブジェクトでなければなりません</translation>
    </message>
    <message>
        <source>edge %1 needs whole numbers &quot;from&quot;, &quot;to&quot; and &quot;port&quot;</source>
        <translation>エッジ %1 には整数の &quot;from&quot;、&quot;to&quot;、&quot;port&quot; が必要です</translation>
    </message>
    <message>
        <source>edge %1: %2</source>
        <translation>エッジ %1: %2</translation>
    </message>
    <message>
        <source>from</source>
        <translation>ブレンド元</translation>
    </message>
    <message>
        <source>into</source>
        <translation>ブレンド先</translation>
    </message>
    <message>
        <source>clip %1</source>
        <translation>クリップ %1</translation>
    </message>
    <message>
        <source>motion</source>
        <translation>モーション</translation>
    </message>
    <message>
        <source>node %1 (%2)</source>
        <translation>ノード %1 (%2)</translation>
    </message>
    <message>
        <source>a %1 node has no parameter &quot;%2&quot;</source>
        <translation>%1 ノードにパラメーター &quot;%2&quot; はありません</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be at least %2</source>
        <translation>&quot;%1&quot; は %2 以上でなければなりません</translation>
    </message>
    <message>
        <source>the graph already has an Output node (node %1)</source>
        <translation>グラフにはすでに出力ノードがあります (ノード %1)</translation>
    </message>
    <message>
        <source>node ids are positive, not %1</source>
        <translation>ノード ID は正の数です (%1 は使えません)</translation>
    </message>
    <message>
        <source>there already is a node %1</source>
        <translation>ノード %1 はすでにあります</translation>
    </message>
    <message>
        <source>there is no node %1</source>
        <translation>ノード %1 はありません</translation>
    </message>
    <message>
        <source>%1 has no output to connect</source>
        <translation>%1 には接続できる出力がありません</translation>
    </message>
    <message>
        <source>%1 has no input %2 (it has %3)</source>
        <translation>%1 には入力 %2 がありません (入力数 %3)</translation>
    </message>
    <message>
        <source>the output of %1 does not fit input &quot;%2&quot; of %3</source>
        <translation>%1 の出力は %3 の入力「%2」に接続できません</translation>
    </message>
    <message>
        <source>input &quot;%1&quot; of %2 is already fed by node %3</source>
        <translation>%2 の入力「%1」にはすでにノード %3 が接続されています</translation>
    </message>
    <message>
        <source>connecting %1 to %2 would make a cycle</source>
        <translation>%1 を %2 に接続すると循環ができてしまいます</translation>
    </message>
    <message>
        <source>node %1 does not feed input %2 of node %3</source>
        <translation>ノード %1 はノード %3 の入力 %2 に接続されていません</translation>
    </message>
    <message>
        <source>input &quot;%1&quot; is not connected</source>
        <translation>入力「%1」が接続されていません</translation>
    </message>
    <message>
        <source>the graph has no Output node</source>
        <translation>グラフに出力ノードがありません</translation>
    </message>
    <message>
        <source>no clip chosen</source>
        <translation>クリップが選択されていません</translation>
    </message>
    <message>
        <source>clips cannot be read here (no loader)</source>
        <translation>ここではクリップを読み込めません (ローダーなし)</translation>
    </message>
    <message>
        <source>a blend of %1 frames is longer than its inputs (%2 and %3 frames)</source>
        <translation>%1 フレームのブレンドは入力 (%2 フレームと %3 フレーム) より長くなっています</translation>
    </message>
    <message>
        <source>%1 inputs need %2 blend lengths, not %3</source>
        <translation>入力 %1 個にはブレンドの長さが %2 個必要です (%3 個あります)</translation>
    </message>
    <message>
        <source>unknown node kind</source>
        <translation>不明なノードの種類</translation>
    </message>
    <message>
        <source>%1 leaves the database folder by &quot;..&quot;; a clip outside it is named by its own absolute path</source>
        <translation>%1 は「..」でデータベースフォルダーの外に出ています。フォルダー外のクリップは絶対パスで指定してください</translation>
    </message>
    <message>
        <source>node %1 has not been evaluated</source>
        <translation>ノード %1 はまだ評価されていません</translation>
    </message>
    <message>
        <source>the graph&apos;s results would take more than %1 MB of memory; a graph this large is not evaluated</source>
        <translation>グラフの結果に %1 MB を超えるメモリが必要になるため、評価しません</translation>
    </message>
    <message>
        <source>a Warp retimes one clip as captured: put it right after a Clip (or a Cut or Mirror of one)</source>
        <translation>ワープは収録されたままのクリップ 1 つのタイミングを変更します。クリップ (またはそのカットかミラー) の直後に置いてください</translation>
    </message>
    <message>
        <source>%1 keys need as many times, not %2</source>
        <translation>キーが %1 個なので、時刻も同じ数だけ必要です (%2 個あります)</translation>
    </message>
    <message>
        <source>keyframe %1 (frame %2 of the clip) is trimmed away</source>
        <translation>キーフレーム %1 (クリップのフレーム %2) はトリミングで範囲外になっています</translation>
    </message>
    <message>
        <source>key %1 does not come after key %2</source>
        <translation>キー %1 がキー %2 の後にありません</translation>
    </message>
    <message>
        <source>retimed, the clip would be too long</source>
        <translation>タイミングを変えるとクリップが長くなりすぎます</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be at most %2</source>
        <translation>&quot;%1&quot; は %2 以下でなければなりません</translation>
    </message>
    <message>
        <source>%1 keys need %2 numbers of drawings, not %3</source>
        <translation>キー %1 個には描いたポーズの数値が %2 個必要です (%3 個あります)</translation>
    </message>
    <message>
        <source>the drawing of key %1 is not a drawn pose</source>
        <translation>キー %1 の絵は描いたポーズになっていません</translation>
    </message>
    <message>
        <source>the drawn poses are not followed: %1</source>
        <translation>描いたポーズに追従していません: %1</translation>
    </message>
    <message>
        <source>keyframe %1 follows its drawing %2%: closer, a joint would move faster than it ever does in its clip</source>
        <translation>キーフレーム %1 は絵に %2% 追従します: それ以上近づけると、関節がクリップ中のどの動きよりも速く動くためです</translation>
    </message>
    <message>
        <source>the route has no points: draw it on the floor plan</source>
        <translation>ルートに点がありません。フロアプランに描いてください</translation>
    </message>
    <message>
        <source>a route&apos;s points are x and z each, so an even count of numbers, not %1</source>
        <translation>ルートの点は x と z の組なので、数の個数は偶数でなければなりません(%1 個ではなく)</translation>
    </message>
    <message>
        <source>%1 pinned keyframes need as many places along the route, not %2</source>
        <translation>固定した %1 個のキーフレームには同じ数のルート上の位置が必要です(%2 個ではなく)</translation>
    </message>
    <message>
        <source>keyframe %1 is pinned to the route, but its pose does not play in the motion</source>
        <translation>キーフレーム %1 はルートに固定されていますが、そのポーズはモーションに現れません</translation>
    </message>
    <message>
        <source>the keyframes pinned to the route play in another order than their pins lie along it: a later one goes where the walk takes it</source>
        <translation>ルートに固定したキーフレームの再生順がルート上のピンの並びと異なります。後のものは歩きの進むところに置かれます</translation>
    </message>
    <message>
        <source>the motion has no walk or run that could go on: it covers %1 m of the route&apos;s %2 m</source>
        <translation>続けられる歩きや走りがモーションにありません。ルート %2 m のうち %1 m だけ進みます</translation>
    </message>
    <message numerus="yes">
        <source>the walk goes on %n more cycle(s) (%1 s) to reach the route&apos;s end: what follows it plays that much later</source>
        <translation>
            <numerusform>ルートの終わりまで歩きをさらに %n サイクル(%1 秒)続けます。その後の動きはその分遅れて再生されます</numerusform>
        </translation>
    </message>
    <message>
        <source>the route is longer than %1 minutes of walking: it is walked only that far</source>
        <translation>ルートが %1 分の歩きより長いため、そこまでしか歩きません</translation>
    </message>
</context>
<context>
    <name>MotionIndexer</name>
    <message>
        <source>no motion in the file</source>
        <translation>ファイルにモーションがありません</translation>
    </message>
    <message>
        <source>%1: no such folder</source>
        <translation>%1: フォルダーがありません</translation>
    </message>
    <message>
        <source>label pattern: %1</source>
        <translation>ラベルのパターン: %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1 is not indexed yet</source>
        <translation>%1 はまだインデックスが作成されていません</translation>
    </message>
    <message>
        <source>%1 was indexed with other keyframe settings</source>
        <translation>%1 は別のキーフレーム設定でインデックスが作成されています</translation>
    </message>
    <message>
        <source>%1 is not a MotionSketch catalog, so it is not replaced; give --catalog a new file or one MotionSketch made</source>
        <translation>%1 は MotionSketch のカタログではないため、置き換えません。--catalog には新しいファイルか MotionSketch が作ったカタログを指定してください</translation>
    </message>
    <message>
        <source>not a regular file (a device, a pipe, a socket or a link to nothing): not read</source>
        <translation>通常のファイルではありません (デバイス、パイプ、ソケット、またはリンク先のないリンク)。読み込みません</translation>
    </message>
    <message>
        <source>cannot be read (%1); tried again on the next index run</source>
        <translation>読み込めません (%1)。次回のインデックス作成で再試行します</translation>
    </message>
    <message>
        <source>reading stopped after %L1 of %L2 bytes (%3); tried again on the next index run</source>
        <translation>%L2 バイト中 %L1 バイトで読み込みが止まりました (%3)。次回のインデックス作成で再試行します</translation>
    </message>
    <message>
        <source>a read error</source>
        <translation>読み込みエラー</translation>
    </message>
    <message>
        <source>a folder that cannot be read (%1): its files are not indexed; tried again on the next run</source>
        <translation>読み込めないフォルダー (%1)。中のファイルはインデックスに入っていません。次回の実行で再試行します</translation>
    </message>
    <message>
        <source>no permission</source>
        <translation>権限がありません</translation>
    </message>
    <message>
        <source>its path is not valid UTF-8 (� stands for the bytes that are not), so it cannot be opened: rename it</source>
        <translation>パスが正しい UTF-8 ではないため開けません (� は読めないバイトを表します)。名前を変更してください</translation>
    </message>
</context>
<context>
    <name>MotionMirror</name>
    <message>
        <source>no frame %1 to mirror about</source>
        <translation>ミラーの基準にするフレーム %1 がありません</translation>
    </message>
    <message>
        <source>cannot find the body&apos;s left and right: </source>
        <translation>体の左右がわかりません: </translation>
    </message>
    <message>
        <source>the skeleton&apos;s sides do not match (%1 against %2): cannot mirror</source>
        <translation>スケルトンの左右が対応しません (%1 と %2): ミラーできません</translation>
    </message>
</context>
<context>
    <name>MotionSequence</name>
    <message>
        <source>nothing to concatenate: no clips</source>
        <translation>連結するものがありません: クリップがありません</translation>
    </message>
    <message>
        <source>%1 clips need %2 transitions, not %3</source>
        <translation>クリップ %1 個にはブレンドが %2 個必要です (%3 個あります)</translation>
    </message>
    <message>
        <source>the blend into clip %1 needs %2 frames but clip %3 has only %4 left after its own blend in</source>
        <translation>クリップ %1 へのブレンドには %2 フレーム必要ですが、クリップ %3 には自身のブレンドの後 %4 フレームしか残っていません</translation>
    </message>
    <message>
        <source>clip %1: %2</source>
        <translation>クリップ %1: %2</translation>
    </message>
</context>
<context>
    <name>MotionSpeed</name>
    <message>
        <source>a speed of %1x is outside %2x to %3x</source>
        <translation>速度 %1 倍は %2 倍から %3 倍の範囲外です</translation>
    </message>
    <message>
        <source>slowing &quot;%1&quot; down %2 times makes it too long</source>
        <translation>「%1」を %2 分の 1 の速さにすると長くなりすぎます</translation>
    </message>
</context>
<context>
    <name>NodeItem</name>
    <message>
        <source>end</source>
        <translation>最後</translation>
    </message>
    <message>
        <source>Evaluates: %1</source>
        <translation>評価結果: %1</translation>
    </message>
    <message>
        <source>Not evaluated yet</source>
        <translation>まだ評価されていません</translation>
    </message>
    <message>
        <source>no clip chosen</source>
        <translation>クリップが選択されていません</translation>
    </message>
    <message>
        <source>frames %1–%2</source>
        <translation>フレーム %1–%2</translation>
    </message>
    <message>
        <source>blends %1</source>
        <translation>ブレンド %1</translation>
    </message>
    <message>
        <source>left ↔ right</source>
        <translation>左 ↔ 右</translation>
    </message>
    <message>
        <source>×%1 speed</source>
        <translation>速度 ×%1</translation>
    </message>
    <message>
        <source>motion</source>
        <translation>モーション</translation>
    </message>
    <message>
        <source>%1 frames cross-fade</source>
        <translation>%1 フレームのクロスフェード</translation>
    </message>
    <message numerus="yes">
        <source>%n keyframe(s) on the sketch&apos;s times</source>
        <translation>
            <numerusform>キーフレーム %n 個をスケッチの時刻に合わせる</numerusform>
        </translation>
    </message>
    <message>
        <source>timing as captured</source>
        <translation>収録どおりのタイミング</translation>
    </message>
    <message>
        <source>follows the drawing %1%</source>
        <translation>絵に %1% 追従</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>no route drawn</source>
        <translation>ルートが描かれていません</translation>
    </message>
    <message>
        <source>%1 m on the floor</source>
        <translation>床上 %1 m</translation>
    </message>
    <message numerus="yes">
        <source>%n keyframe(s) pinned</source>
        <translation>
            <numerusform>%n 個のキーフレームを固定</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>PoseKeyframe</name>
    <message>
        <source>%1 has no take %2</source>
        <translation>%1 にテイク %2 はありません</translation>
    </message>
    <message>
        <source>%1 has no frame %2</source>
        <translation>%1 にフレーム %2 はありません</translation>
    </message>
</context>
<context>
    <name>Project</name>
    <message>
        <source>the project has no composition yet (Generate Motion makes one)</source>
        <translation>プロジェクトにはまだ合成がありません (「モーションを生成」で作れます)</translation>
    </message>
</context>
<context>
    <name>ProjectFile</name>
    <message>
        <source>%1: &quot;%2&quot; is not a text</source>
        <translation>%1: &quot;%2&quot; は文字列ではありません</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is %3 characters long (at most %4)</source>
        <translation>%1: &quot;%2&quot; は %3 文字あります (最大 %4 文字)</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; holds a NUL character</source>
        <translation>%1: &quot;%2&quot; に NUL 文字が含まれています</translation>
    </message>
    <message>
        <source>&quot;database&quot; is not an object</source>
        <translation>&quot;database&quot; がオブジェクトではありません</translation>
    </message>
    <message>
        <source>database</source>
        <translation>データベース</translation>
    </message>
    <message>
        <source>database: an &quot;absolute_&quot; path is relative</source>
        <translation>データベース: &quot;absolute_&quot; のパスが相対パスになっています</translation>
    </message>
    <message>
        <source>database: a catalog but no folder</source>
        <translation>データベース: カタログはありますがフォルダーがありません</translation>
    </message>
    <message>
        <source>%1: not an object</source>
        <translation>%1: オブジェクトではありません</translation>
    </message>
    <message>
        <source>%1: no &quot;path&quot;</source>
        <translation>%1: &quot;path&quot; がありません</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a whole number of at least %3</source>
        <translation>%1: &quot;%2&quot; が %3 以上の整数ではありません</translation>
    </message>
    <message>
        <source>%1: the matched span ends (frame %2) before it starts (frame %3)</source>
        <translation>%1: 一致区間の終わり (フレーム %2) が始まり (フレーム %3) より前です</translation>
    </message>
    <message>
        <source>%1: &quot;cost&quot; is not a finite number</source>
        <translation>%1: &quot;cost&quot; が有限の数値ではありません</translation>
    </message>
    <message>
        <source>%1: &quot;matches&quot; is not a list</source>
        <translation>%1: &quot;matches&quot; がリストではありません</translation>
    </message>
    <message>
        <source>%1: %2 matches (at most %3)</source>
        <translation>%1: 一致が %2 件あります (最大 %3 件)</translation>
    </message>
    <message>
        <source>%1, match %2: not a pair of a keyframe and a frame number</source>
        <translation>%1、一致 %2: キーフレームとフレーム番号の組ではありません</translation>
    </message>
    <message>
        <source>&quot;segments&quot; is not a list</source>
        <translation>&quot;segments&quot; がリストではありません</translation>
    </message>
    <message>
        <source>%1 segments of choices, but the sketch has %2 segments</source>
        <translation>選択は %1 セグメント分ありますが、スケッチのセグメントは %2 個です</translation>
    </message>
    <message>
        <source>segment %1</source>
        <translation>セグメント %1</translation>
    </message>
    <message>
        <source>%1, chosen result</source>
        <translation>%1、選択した結果</translation>
    </message>
    <message>
        <source>%1: &quot;results&quot; is not a list</source>
        <translation>%1: &quot;results&quot; がリストではありません</translation>
    </message>
    <message>
        <source>%1: %2 results (at most %3)</source>
        <translation>%1: 結果が %2 件あります (最大 %3 件)</translation>
    </message>
    <message>
        <source>%1, result %2</source>
        <translation>%1、結果 %2</translation>
    </message>
    <message>
        <source>&quot;ui&quot; is not an object</source>
        <translation>&quot;ui&quot; がオブジェクトではありません</translation>
    </message>
    <message>
        <source>ui: current segment %1 does not exist (the sketch has %2, numbered from 0)</source>
        <translation>ui: 現在のセグメント %1 がありません (スケッチのセグメントは %2 個、0 始まり)</translation>
    </message>
    <message>
        <source>ui: the playhead frame is not a whole number of at least 0</source>
        <translation>ui: 再生ヘッドのフレームが 0 以上の整数ではありません</translation>
    </message>
    <message>
        <source>not a MotionSketch project (no &quot;format&quot;: &quot;%1&quot;)</source>
        <translation>MotionSketch のプロジェクトではありません (&quot;format&quot;: &quot;%1&quot; がありません)</translation>
    </message>
    <message>
        <source>project version %1 is not one this program reads (it reads %2)</source>
        <translation>プロジェクトのバージョン %1 はこのプログラムでは読めません (読めるのは %2)</translation>
    </message>
    <message>
        <source>no &quot;sketch&quot; object</source>
        <translation>&quot;sketch&quot; オブジェクトがありません</translation>
    </message>
    <message>
        <source>sketch: %1</source>
        <translation>スケッチ: %1</translation>
    </message>
    <message>
        <source>&quot;graph&quot; is not an object</source>
        <translation>&quot;graph&quot; がオブジェクトではありません</translation>
    </message>
    <message>
        <source>%1 bytes: a project file holds at most %2</source>
        <translation>%1 バイト: プロジェクトファイルは最大 %2 バイトです</translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation>ファイルが空です</translation>
    </message>
    <message>
        <source>%1 values in %2 lists and objects: more than a project holds</source>
        <translation>リストとオブジェクト %2 個に値が %1 個: プロジェクトに収まる量を超えています</translation>
    </message>
    <message>
        <source>not JSON: line %1 (offset %2): %3</source>
        <translation>JSON ではありません: %1 行目 (オフセット %2): %3</translation>
    </message>
    <message>
        <source>not a project file: the top level is not an object</source>
        <translation>プロジェクトファイルではありません: 最上位がオブジェクトではありません</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1: ファイルがありません</translation>
    </message>
    <message>
        <source>%1: a folder, not a project file</source>
        <translation>%1: プロジェクトファイルではなくフォルダーです</translation>
    </message>
    <message>
        <source>%1: %2 MB: a project file holds at most %3 MB</source>
        <translation>%1: %2 MB: プロジェクトファイルは最大 %3 MB です</translation>
    </message>
    <message>
        <source>&quot;character&quot; is not an object</source>
        <translation>&quot;character&quot; がオブジェクトではありません</translation>
    </message>
    <message>
        <source>character</source>
        <translation>キャラクター</translation>
    </message>
    <message>
        <source>character: the take is not a whole number of at least 0</source>
        <translation>キャラクター: テイクが 0 以上の整数ではありません</translation>
    </message>
    <message>
        <source>&quot;export&quot; is not an object</source>
        <translation>&quot;export&quot; がオブジェクトではありません</translation>
    </message>
    <message>
        <source>character: the reference frame is not a whole number of at least 0</source>
        <translation>キャラクター: 基準フレームが 0 以上の整数ではありません</translation>
    </message>
</context>
<context>
    <name>ProjectRecovery</name>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: not a recovery file this program reads</source>
        <translation>%1: このプログラムで読める復元用ファイルではありません</translation>
    </message>
    <message>
        <source>cannot create the recovery folder %1</source>
        <translation>復元用フォルダー %1 を作成できません</translation>
    </message>
    <message>
        <source>cannot lock the recovery file %1 (error %2)</source>
        <translation>復元用ファイル %1 をロックできません (エラー %2)</translation>
    </message>
</context>
<context>
    <name>Query</name>
    <message>
        <source>no frames given</source>
        <translation>フレームが指定されていません</translation>
    </message>
    <message>
        <source>frame %1 is outside 0-%2</source>
        <translation>フレーム %1 は 0〜%2 の範囲外です</translation>
    </message>
</context>
<context>
    <name>ReferencePose</name>
    <message>
        <source>frame %1</source>
        <translation>フレーム %1</translation>
    </message>
    <message>
        <source>rest pose</source>
        <translation>レストポーズ</translation>
    </message>
    <message>
        <source>T-pose (%1)</source>
        <translation>T ポーズ (%1)</translation>
    </message>
    <message>
        <source>A-pose (%1)</source>
        <translation>A ポーズ (%1)</translation>
    </message>
</context>
<context>
    <name>ResultComparison</name>
    <message>
        <source>Keyframe %1</source>
        <translation>キーフレーム %1</translation>
    </message>
</context>
<context>
    <name>Retarget</name>
    <message>
        <source>cannot retarget: a clip has no frames</source>
        <translation>リターゲットできません: フレームのないクリップがあります</translation>
    </message>
    <message>
        <source>cannot retarget &quot;%1&quot;: it is %2</source>
        <translation>「%1」をリターゲットできません: %2</translation>
    </message>
    <message>
        <source>cannot retarget onto the rig of &quot;%1&quot;: it is %2</source>
        <translation>「%1」のリグにリターゲットできません: %2</translation>
    </message>
    <message>
        <source>cannot retarget &quot;%1&quot;: its legs have no length</source>
        <translation>「%1」をリターゲットできません: 脚の長さが 0 です</translation>
    </message>
</context>
<context>
    <name>SegmentChoiceModel</name>
    <message numerus="yes">
        <source>%1 · %n clip(s), best %2</source>
        <translation>
            <numerusform>%1 · クリップ %n 個、最良: %2</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 · %n clip(s)</source>
        <translation>
            <numerusform>%1 · クリップ %n 個</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>SketchFile</name>
    <message>
        <source>line %1, column %2 (offset %3)</source>
        <translation>%1 行目、%2 列目 (オフセット %3)</translation>
    </message>
    <message>
        <source>not JSON: %1: %2 is not a finite number</source>
        <translation>JSON ではありません: %1: %2 は有限の数値ではありません</translation>
    </message>
    <message>
        <source>not JSON: %1: %2</source>
        <translation>JSON ではありません: %1: %2</translation>
    </message>
    <message>
        <source>keyframe %1, joint %2</source>
        <translation>キーフレーム %1、関節 %2</translation>
    </message>
    <message>
        <source>keyframe %1, stroke %2, point %3</source>
        <translation>キーフレーム %1、ストローク %2、点 %3</translation>
    </message>
    <message>
        <source>keyframe %1, stroke %2</source>
        <translation>キーフレーム %1、ストローク %2</translation>
    </message>
    <message>
        <source>keyframe %1</source>
        <translation>キーフレーム %1</translation>
    </message>
    <message>
        <source>%1: coordinate %2 is not finite</source>
        <translation>%1: 座標 %2 が有限の値ではありません</translation>
    </message>
    <message>
        <source>%1: coordinate %2 is out of range (at most %3 pixels from the origin)</source>
        <translation>%1: 座標 %2 が範囲外です (原点から最大 %3 ピクセル)</translation>
    </message>
    <message>
        <source>not a MotionSketch sketch: no &quot;format&quot; tag</source>
        <translation>MotionSketch のスケッチではありません: &quot;format&quot; タグがありません</translation>
    </message>
    <message>
        <source>not text</source>
        <translation>文字列以外の値</translation>
    </message>
    <message>
        <source>not a MotionSketch sketch: &quot;format&quot; is %1, not &quot;%2&quot;</source>
        <translation>MotionSketch のスケッチではありません: &quot;format&quot; が &quot;%2&quot; ではなく %1 です</translation>
    </message>
    <message>
        <source>no &quot;version&quot;</source>
        <translation>&quot;version&quot; がありません</translation>
    </message>
    <message>
        <source>&quot;version&quot; must be a whole number from 1</source>
        <translation>&quot;version&quot; は 1 以上の整数でなければなりません</translation>
    </message>
    <message>
        <source>version %1: written by a newer MotionSketch (this one reads version %2)</source>
        <translation>バージョン %1: 新しい MotionSketch で書かれています (このバージョンで読めるのはバージョン %2)</translation>
    </message>
    <message>
        <source>&quot;canvas&quot; is not an object</source>
        <translation>&quot;canvas&quot; がオブジェクトではありません</translation>
    </message>
    <message>
        <source>canvas: &quot;%1&quot; must be a number from 1 to %2</source>
        <translation>canvas: &quot;%1&quot; は 1〜%2 の数値でなければなりません</translation>
    </message>
    <message>
        <source>%1: not an array of 2 to 4 numbers ([x, y], [x, y, milliseconds] or [x, y, milliseconds, pressure])</source>
        <translation>%1: 2〜4 個の数値の配列 ([x, y]、[x, y, ミリ秒]、[x, y, ミリ秒, 筆圧]) ではありません</translation>
    </message>
    <message>
        <source>%1: time %2 ms is out of range (at most %3)</source>
        <translation>%1: 時刻 %2 ms が範囲外です (最大 %3)</translation>
    </message>
    <message>
        <source>%1: pressure %2 is out of range (0 to 1)</source>
        <translation>%1: 筆圧 %2 が範囲外です (0〜1)</translation>
    </message>
    <message>
        <source>%1: not an object</source>
        <translation>%1: オブジェクトではありません</translation>
    </message>
    <message>
        <source>%1: unknown pen %2 (&quot;body&quot; or &quot;left&quot;)</source>
        <translation>%1: 不明なペン %2 (&quot;body&quot; または &quot;left&quot;)</translation>
    </message>
    <message>
        <source>(not text)</source>
        <translation>(文字列以外の値)</translation>
    </message>
    <message>
        <source>%1: no &quot;points&quot; list</source>
        <translation>%1: &quot;points&quot; リストがありません</translation>
    </message>
    <message>
        <source>%1: a stroke with no points</source>
        <translation>%1: 点のないストロークです</translation>
    </message>
    <message>
        <source>keyframe %1: &quot;joints&quot; is not an object</source>
        <translation>キーフレーム %1: &quot;joints&quot; がオブジェクトではありません</translation>
    </message>
    <message>
        <source>keyframe %1, joints: unknown joint &quot;%2&quot;</source>
        <translation>キーフレーム %1、joints: 不明な関節「%2」</translation>
    </message>
    <message>
        <source>%1: not an array of 2 numbers</source>
        <translation>%1: 2 個の数値の配列ではありません</translation>
    </message>
    <message>
        <source>keyframe %1, joints: no %2</source>
        <translation>キーフレーム %1、joints: %2 がありません</translation>
    </message>
    <message>
        <source>%1: &quot;time&quot; is not a number</source>
        <translation>%1: &quot;time&quot; が数値ではありません</translation>
    </message>
    <message>
        <source>%1: time %2 is not finite</source>
        <translation>%1: 時刻 %2 が有限の値ではありません</translation>
    </message>
    <message>
        <source>%1: time %2 s is out of range (at most %3)</source>
        <translation>%1: 時刻 %2 秒が範囲外です (最大 %3)</translation>
    </message>
    <message>
        <source>%1: no &quot;strokes&quot; list</source>
        <translation>%1: &quot;strokes&quot; リストがありません</translation>
    </message>
    <message>
        <source>&quot;segments&quot; is not a list of lists of keyframe numbers</source>
        <translation>&quot;segments&quot; がキーフレーム番号のリストのリストではありません</translation>
    </message>
    <message>
        <source>segment %1: not a list of keyframe numbers</source>
        <translation>セグメント %1: キーフレーム番号のリストではありません</translation>
    </message>
    <message>
        <source>segment %1 is empty</source>
        <translation>セグメント %1 が空です</translation>
    </message>
    <message>
        <source>segment %1: %2 entries, but the sketch has %3 keyframes</source>
        <translation>セグメント %1: 要素が %2 個ありますが、スケッチのキーフレームは %3 個です</translation>
    </message>
    <message>
        <source>segment %1: an entry is not a keyframe number</source>
        <translation>セグメント %1: キーフレーム番号でない要素があります</translation>
    </message>
    <message>
        <source>segment %1: keyframe %2 does not exist (the sketch has %3 keyframes, numbered from 0)</source>
        <translation>セグメント %1: キーフレーム %2 がありません (スケッチのキーフレームは %3 個、0 始まり)</translation>
    </message>
    <message>
        <source>segment %1: keyframe %2 appears twice</source>
        <translation>セグメント %1: キーフレーム %2 が重複しています</translation>
    </message>
    <message>
        <source>segment %1: keyframe %2 is already in segment %3</source>
        <translation>セグメント %1: キーフレーム %2 はすでにセグメント %3 に入っています</translation>
    </message>
    <message>
        <source>%1 bytes: a sketch file holds at most %2</source>
        <translation>%1 バイト: スケッチファイルは最大 %2 バイトです</translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation>ファイルが空です</translation>
    </message>
    <message>
        <source>%1 points: a sketch holds at most %2</source>
        <translation>点 %1 個: スケッチに入る点は最大 %2 個です</translation>
    </message>
    <message>
        <source>%1 values: more than a sketch of %2 points holds</source>
        <translation>値 %1 個: 点 %2 個のスケッチに収まる量を超えています</translation>
    </message>
    <message>
        <source>not a sketch file: the top level is not an object</source>
        <translation>スケッチファイルではありません: 最上位がオブジェクトではありません</translation>
    </message>
    <message>
        <source>no &quot;keyframes&quot; list</source>
        <translation>&quot;keyframes&quot; リストがありません</translation>
    </message>
    <message>
        <source>%1 keyframes: a sketch holds at most %2</source>
        <translation>キーフレーム %1 個: スケッチに入るキーフレームは最大 %2 個です</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1: ファイルがありません</translation>
    </message>
    <message>
        <source>%1: a folder, not a sketch file</source>
        <translation>%1: スケッチファイルではなくフォルダーです</translation>
    </message>
    <message>
        <source>%1: %2 MB: a sketch file holds at most %3 MB</source>
        <translation>%1: %2 MB: スケッチファイルは最大 %3 MB です</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: larger than %2 MB</source>
        <translation>%1: %2 MB を超えています</translation>
    </message>
    <message>
        <source>%1: not a regular file (a pipe or a device), not a sketch file</source>
        <translation>%1: 通常のファイルではありません (パイプまたはデバイス)。スケッチファイルではありません</translation>
    </message>
    <message>
        <source>keyframe %1: &quot;any&quot; is not a list of limbs</source>
        <translation>キーフレーム %1: &quot;any&quot; が手足のリストではありません</translation>
    </message>
    <message>
        <source>keyframe %1, any: unknown limb &quot;%2&quot; (left_arm, right_arm or legs)</source>
        <translation>キーフレーム %1、any: 不明な手足 &quot;%2&quot; (left_arm、right_arm、legs のいずれか)</translation>
    </message>
    <message>
        <source>not a name</source>
        <translation>名前以外の値</translation>
    </message>
    <message>
        <source>&quot;path&quot; is not an object with &quot;points&quot;</source>
        <translation>&quot;path&quot; が &quot;points&quot; を持つオブジェクトではありません</translation>
    </message>
    <message>
        <source>path: units must be &quot;m&quot; (metres on the output&apos;s floor)</source>
        <translation>path: units は &quot;m&quot;(出力の床面上のメートル)でなければなりません</translation>
    </message>
    <message>
        <source>path: no &quot;points&quot; list</source>
        <translation>path: &quot;points&quot; のリストがありません</translation>
    </message>
    <message>
        <source>path: a route needs at least two points</source>
        <translation>path: 経路には少なくとも 2 点が必要です</translation>
    </message>
    <message>
        <source>path: %1 points, a route holds at most %2</source>
        <translation>path: %1 点あります。経路は最大 %2 点までです</translation>
    </message>
    <message>
        <source>path: point %1 is not [x, z]</source>
        <translation>path: 点 %1 が [x, z] ではありません</translation>
    </message>
    <message>
        <source>path: point %1 is more than %2 m from the origin</source>
        <translation>path: 点 %1 が原点から %2 m 以上離れています</translation>
    </message>
    <message>
        <source>path: &quot;pins&quot; is not a list</source>
        <translation>path: &quot;pins&quot; がリストではありません</translation>
    </message>
    <message>
        <source>path: a pin names no keyframe of the sketch (it has %1, numbered from 0)</source>
        <translation>path: ピンがスケッチのキーフレームを指していません(キーフレームは %1 個、0 から番号付け)</translation>
    </message>
    <message>
        <source>path: keyframe %1&apos;s pin is not at 0..1 of the route</source>
        <translation>path: キーフレーム %1 のピンが経路の 0..1 の範囲にありません</translation>
    </message>
    <message>
        <source>path: keyframe %1 is pinned twice</source>
        <translation>path: キーフレーム %1 が二度ピン留めされています</translation>
    </message>
    <message>
        <source>keyframe %1, trail %2, point %3</source>
        <translation>キーフレーム %1、軌跡 %2、点 %3</translation>
    </message>
    <message>
        <source>keyframe %1, trail %2</source>
        <translation>キーフレーム %1、軌跡 %2</translation>
    </message>
    <message>
        <source>keyframe %1: &quot;trails&quot; is not a list</source>
        <translation>キーフレーム %1: &quot;trails&quot; がリストではありません</translation>
    </message>
    <message>
        <source>%1: not an object with &quot;joint&quot; and &quot;points&quot;</source>
        <translation>%1: &quot;joint&quot; と &quot;points&quot; を持つオブジェクトではありません</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is no joint a trail is drawn from (Pelvis, LeftWrist, RightWrist, LeftAnkle or RightAnkle)</source>
        <translation>%1: &quot;%2&quot; は軌跡を描ける関節ではありません (Pelvis、LeftWrist、RightWrist、LeftAnkle、RightAnkle のいずれか)</translation>
    </message>
    <message>
        <source>%1: a second trail of %2</source>
        <translation>%1: %2 の軌跡が 2 本目です</translation>
    </message>
    <message>
        <source>%1: no &quot;points&quot; list of at least two points</source>
        <translation>%1: 2 点以上の &quot;points&quot; リストがありません</translation>
    </message>
    <message>
        <source>%1: the trails hold more than %2 points</source>
        <translation>%1: 軌跡の点が %2 個を超えています</translation>
    </message>
</context>
<context>
    <name>SketchQuery</name>
    <message>
        <source>no example pose to lift the figure with</source>
        <translation>棒人間を 3D 化するための例のポーズがありません</translation>
    </message>
    <message>
        <source>segment %1: no keyframe could be read (%2)</source>
        <translation>セグメント %1: 読み取れたキーフレームがありません (%2)</translation>
    </message>
    <message>
        <source>the sketch has no keyframes to search</source>
        <translation>スケッチに検索するキーフレームがありません</translation>
    </message>
    <message>
        <source>segment %1 has no keyframe to search</source>
        <translation>セグメント %1 に検索するキーフレームがありません</translation>
    </message>
</context>
<context>
    <name>SketchRecognizer</name>
    <message>
        <source>no body line found</source>
        <translation>胴体の線が見つかりません</translation>
    </message>
    <message>
        <source>no legs found below the body line</source>
        <translation>胴体の線の下に脚が見つかりません</translation>
    </message>
    <message>
        <source>no second leg found</source>
        <translation>もう一方の脚が見つかりません</translation>
    </message>
    <message>
        <source>left elbow (straight arm): placed by proportion</source>
        <translation>左肘 (腕がまっすぐ): 体の比率から配置しました</translation>
    </message>
    <message>
        <source>right elbow (straight arm): placed by proportion</source>
        <translation>右肘 (腕がまっすぐ): 体の比率から配置しました</translation>
    </message>
    <message>
        <source>left knee (straight leg): placed by proportion</source>
        <translation>左膝 (脚がまっすぐ): 体の比率から配置しました</translation>
    </message>
    <message>
        <source>right knee (straight leg): placed by proportion</source>
        <translation>右膝 (脚がまっすぐ): 体の比率から配置しました</translation>
    </message>
    <message>
        <source>head (not drawn): at the end of the neck line</source>
        <translation>頭 (描かれていません): 首の線の先にあるものとしました</translation>
    </message>
    <message>
        <source>head (not drawn): above the neck</source>
        <translation>頭 (描かれていません): 首の上にあるものとしました</translation>
    </message>
    <message>
        <source>nothing is drawn</source>
        <translation>何も描かれていません</translation>
    </message>
    <message>
        <source>the drawing is too small to read</source>
        <translation>スケッチが小さすぎて認識できません</translation>
    </message>
    <message>
        <source>the strokes do not make a stick figure</source>
        <translation>ストロークが棒人間になっていません</translation>
    </message>
    <message>
        <source>only a head is drawn</source>
        <translation>頭しか描かれていません</translation>
    </message>
    <message>
        <source>no lines for a body found</source>
        <translation>体になる線が見つかりません</translation>
    </message>
    <message>
        <source>strokes are left over: draw one stick figure per keyframe</source>
        <translation>ストロークが余っています: キーフレームごとに棒人間を 1 体描いてください</translation>
    </message>
    <message>
        <source>the strokes hardly make a stick figure</source>
        <translation>ストロークがほとんど棒人間の形になっていません</translation>
    </message>
    <message>
        <source>upper body only, the legs are not searched</source>
        <translation>上半身のみ。脚は検索しません</translation>
    </message>
    <message>
        <source>the trunk and head only, no limb is searched</source>
        <translation>胴と頭のみ。手足は検索しません</translation>
    </message>
    <message>
        <source>the arms are not searched</source>
        <translation>腕は検索しません</translation>
    </message>
    <message>
        <source>the left arm</source>
        <translation>左腕</translation>
    </message>
    <message>
        <source>the right arm</source>
        <translation>右腕</translation>
    </message>
    <message>
        <source>one arm</source>
        <translation>片腕</translation>
    </message>
    <message>
        <source>upper body only, the legs and %1 are not searched</source>
        <translation>上半身のみ。脚と%1は検索しません</translation>
    </message>
    <message>
        <source>%1 is not searched</source>
        <translation>%1は検索しません</translation>
    </message>
    <message>
        <source>without a head the strokes hardly make a stick figure: draw the head</source>
        <translation>頭がないと、ストロークがほとんど棒人間の形になっていません。頭を描いてください</translation>
    </message>
</context>
<context>
    <name>StoryboardCommand</name>
    <message>
        <source>Clear drawing</source>
        <translation>絵を消去</translation>
    </message>
    <message>
        <source>Draw stroke</source>
        <translation>ストロークを描く</translation>
    </message>
    <message>
        <source>Erase stroke</source>
        <translation>ストロークを消す</translation>
    </message>
    <message>
        <source>Move keyframe in time</source>
        <translation>キーフレームの時刻を移動</translation>
    </message>
    <message>
        <source>Start a segment</source>
        <translation>セグメントを開始</translation>
    </message>
    <message>
        <source>Join the segment before</source>
        <translation>前のセグメントに結合</translation>
    </message>
    <message>
        <source>Clear the route</source>
        <translation>ルートを消す</translation>
    </message>
    <message>
        <source>Draw the route</source>
        <translation>ルートを描く</translation>
    </message>
    <message>
        <source>Pin the keyframe to the route</source>
        <translation>キーフレームをルートに固定</translation>
    </message>
    <message>
        <source>Unpin the keyframe</source>
        <translation>キーフレームの固定を外す</translation>
    </message>
</context>
<context>
    <name>TimeWarp</name>
    <message>
        <source>%1 keyframes need as many times, not %2</source>
        <translation>キーフレームが %1 個なので、時刻も同じ数だけ必要です (%2 個あります)</translation>
    </message>
    <message>
        <source>there are no frames to retime</source>
        <translation>タイミングを変えるフレームがありません</translation>
    </message>
    <message>
        <source>the speeds allowed, %1x to %2x, are no range</source>
        <translation>許容する速度 %1 倍〜%2 倍が正しい範囲になっていません</translation>
    </message>
    <message>
        <source>keyframe %1 is outside the clip (frame %2 at %3)</source>
        <translation>キーフレーム %1 がクリップの外にあります (フレーム %2、時刻 %3)</translation>
    </message>
    <message>
        <source>keyframe %1 does not come after keyframe %2</source>
        <translation>キーフレーム %1 がキーフレーム %2 の後にありません</translation>
    </message>
    <message>
        <source>%1 frames need %2 speed limits, not %3</source>
        <translation>%1 フレームには速度の上限が %2 個必要ですが、%3 個あります</translation>
    </message>
    <message>
        <source>the speed limit of frame %1 is no number</source>
        <translation>フレーム %1 の速度の上限が不正な数値です</translation>
    </message>
    <message numerus="yes">
        <source>keyframe %1 plays %n frame(s) late</source>
        <translation>
            <numerusform>キーフレーム %1 は %n フレーム遅れて再生されます</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>keyframe %1 plays %n frame(s) early</source>
        <translation>
            <numerusform>キーフレーム %1 は %n フレーム早く再生されます</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: sooner, a joint would move faster than it ever does in its clip</source>
        <translation>%1: それより早いと、関節がクリップ中のどの動きよりも速く動くためです</translation>
    </message>
    <message>
        <source>%1: its clip would have to play faster than %2x or slower than %3x</source>
        <translation>%1: クリップを %2 倍より速く、または %3 倍より遅く再生する必要があるためです</translation>
    </message>
</context>
<context>
    <name>TransitionCost</name>
    <message>
        <source>%1 is not a humanoid</source>
        <translation>%1 は人型ではありません</translation>
    </message>
    <message>
        <source>%1 has no frame %2 to join at</source>
        <translation>%1 につなぎ目のフレーム %2 がありません</translation>
    </message>
    <message>
        <source>%1 has fewer than two frames</source>
        <translation>%1 のフレームが 2 つ未満です</translation>
    </message>
</context>
<context>
    <name>WalkCycle</name>
    <message>
        <source>frames %1 to %2 are no cycle of a clip of %3 frames</source>
        <translation>フレーム %1 から %2 は %3 フレームのクリップのサイクルではありません</translation>
    </message>
</context>
<context>
    <name>WholeFile</name>
    <message>
        <source>%1: only %L2 of %L3 bytes could be written (is the disk full?); nothing was changed there</source>
        <translation>%1: %L3 バイトのうち %L2 バイトしか書き込めませんでした (ディスクがいっぱいではありませんか?)。元のファイルは変更していません</translation>
    </message>
    <message>
        <source>%1 is a symbolic link to %2; it is not written through (remove the link, or write to the file it names)</source>
        <translation>%1 は %2 へのシンボリックリンクです。リンク先には書き込みません (リンクを削除するか、リンク先のファイルに書き出してください)</translation>
    </message>
    <message>
        <source>%1 is not a regular file; nothing written</source>
        <translation>%1 は通常のファイルではありません。何も書き込んでいません</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Sketch-based motion search and editing</source>
        <translation>スケッチによるモーション検索と編集</translation>
    </message>
    <message>
        <source>A folder of motion files to index and search</source>
        <translation>インデックスを作成して検索するモーションファイルのフォルダー</translation>
    </message>
    <message>
        <source>Quit after &lt;ms&gt; milliseconds (for smoke tests)</source>
        <translation>&lt;ms&gt; ミリ秒後に終了 (スモークテスト用)</translation>
    </message>
    <message>
        <source>A project (.msproj), a motion file or a sketch (.json) to open</source>
        <translation>開くプロジェクト (.msproj)、モーションファイル、またはスケッチ (.json)</translation>
    </message>
    <message>
        <source>Autosave every &lt;ms&gt; milliseconds (10000 unless told)</source>
        <translation>&lt;ms&gt; ミリ秒ごとに自動保存 (指定がなければ 10000)</translation>
    </message>
</context>
<context>
    <name>ms::ClipListView</name>
    <message>
        <source>&amp;Use This Pose as Keyframe (frame %1)</source>
        <translation>このポーズをキーフレームにする (フレーム %1)(&amp;U)</translation>
    </message>
</context>
<context>
    <name>ms::ClipViewer</name>
    <message>
        <source>humanoid, by its joint names</source>
        <translation>人型 (関節名から対応付け)</translation>
    </message>
    <message>
        <source>humanoid, by the skeleton&apos;s shape</source>
        <translation>人型 (スケルトンの形から対応付け)</translation>
    </message>
    <message>
        <source>humanoid, as mapped by hand</source>
        <translation>人型 (手動で対応付け)</translation>
    </message>
    <message>
        <source>%1 has no take %2</source>
        <translation>%1 にテイク %2 はありません</translation>
    </message>
    <message>
        <source>Cannot open motion</source>
        <translation>モーションを開けません</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 を開きました</translation>
    </message>
    <message>
        <source>&amp;Import Motion…</source>
        <translation>モーションの読み込み(&amp;I)…</translation>
    </message>
    <message>
        <source>Recent &amp;Motions</source>
        <translation>最近使ったモーション(&amp;M)</translation>
    </message>
    <message>
        <source>%1 (missing)</source>
        <translation>%1 (見つかりません)</translation>
    </message>
    <message>
        <source>This file cannot be found</source>
        <translation>このファイルが見つかりません</translation>
    </message>
    <message>
        <source>Motion missing</source>
        <translation>モーションが見つかりません</translation>
    </message>
    <message>
        <source>%1 is no longer there; it is removed from the recent motions.</source>
        <translation>%1 はもうありません。最近使ったモーションから削除します。</translation>
    </message>
    <message>
        <source>Remove Missing Files</source>
        <translation>見つからないファイルを削除</translation>
    </message>
    <message>
        <source>Clear Menu</source>
        <translation>履歴を消去</translation>
    </message>
    <message>
        <source>&amp;Export Motion…</source>
        <translation>モーションの書き出し(&amp;E)…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Import Motion</source>
        <translation>モーションの読み込み</translation>
    </message>
    <message>
        <source>Motion files (%1);;All files (*)</source>
        <translation>モーションファイル (%1);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>Nothing to export: choose a clip or import a motion first</source>
        <translation>書き出すものがありません: 先にクリップを選ぶかモーションを読み込んでください</translation>
    </message>
    <message>
        <source>Export Motion</source>
        <translation>モーションの書き出し</translation>
    </message>
    <message>
        <source>FBX (*.fbx);;BVH (*.bvh);;glTF binary (*.glb)</source>
        <translation>FBX (*.fbx);;BVH (*.bvh);;glTF バイナリ (*.glb)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>書き出しに失敗しました</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 を書き出しました</translation>
    </message>
    <message>
        <source>%L1 joints · %L2 frames · %L3 fps · %4</source>
        <translation>関節 %L1 · %L2 フレーム · %L3 fps · %4</translation>
    </message>
    <message>
        <source>%1 — MotionSketch</source>
        <translation>%1 — MotionSketch</translation>
    </message>
    <message>
        <source>Frames %1–%2 selected (%L3 frames, %L4 s)</source>
        <translation>フレーム %1–%2 を選択 (%L3 フレーム、%L4 秒)</translation>
    </message>
    <message>
        <source>%1%2: drag a key pose from its Motion Belt into the storyboard to search for it</source>
        <translation>%1%2: モーションベルトのキーポーズをストーリーボードにドラッグすると、そのポーズで検索します</translation>
    </message>
    <message>
        <source> [%1]</source>
        <translation> [%1]</translation>
    </message>
    <message>
        <source>&amp;Play / Pause</source>
        <translation>再生 / 一時停止(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Next Frame</source>
        <translation>次のフレーム(&amp;N)</translation>
    </message>
    <message>
        <source>P&amp;revious Frame</source>
        <translation>前のフレーム(&amp;R)</translation>
    </message>
    <message>
        <source>Next &amp;Key Pose</source>
        <translation>次のキーポーズ(&amp;K)</translation>
    </message>
    <message>
        <source>Previous K&amp;ey Pose</source>
        <translation>前のキーポーズ(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Frame All</source>
        <translation>全体を表示(&amp;F)</translation>
    </message>
</context>
<context>
    <name>ms::CompositionController</name>
    <message>
        <source>Makes the chosen result its segment&apos;s clip and composes the motion again (Enter or a double-click in the list)</source>
        <translation>選んだ結果をそのセグメントのクリップにして、モーションを合成し直します (一覧で Enter またはダブルクリック)</translation>
    </message>
    <message>
        <source>&amp;Use This Clip for Segment %1</source>
        <translation>このクリップをセグメント %1 に使う(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Use This Clip for Its Segment</source>
        <translation>このクリップをそのセグメントに使う(&amp;U)</translation>
    </message>
    <message>
        <source>Use This &amp;Clip for Segment %1</source>
        <translation>このクリップをセグメント %1 に使う(&amp;C)</translation>
    </message>
    <message>
        <source>Generate motion</source>
        <translation>モーションの生成</translation>
    </message>
    <message numerus="yes">
        <source>Composed %1 (%n frames); Edit ▸ Undo brings back the graph before</source>
        <translation>
            <numerusform>%1 を合成しました (%n フレーム)。「編集 ▸ 元に戻す」で前のグラフに戻せます</numerusform>
        </translation>
    </message>
    <message>
        <source>Segment %1 has no matching clips yet: draw its keyframes, or wait for its search</source>
        <translation>セグメント %1 にはまだ一致するクリップがありません。キーフレームを描くか、検索が終わるのを待ってください</translation>
    </message>
    <message>
        <source>Segment %1 will use %2; segment %3 has no matching clip yet, so there is no motion to compose: draw it, or wait for its search</source>
        <translation>セグメント %1 には %2 を使います。セグメント %3 にはまだ一致するクリップがないため、合成するモーションがありません。描くか、検索が終わるのを待ってください</translation>
    </message>
    <message>
        <source>Use %1 for segment %2</source>
        <translation>セグメント %2 に %1 を使う</translation>
    </message>
    <message>
        <source>Segment %1 now uses %2 (result %3) and the motion is composed again; Edit ▸ Undo brings back the graph before</source>
        <translation>セグメント %1 に %2 (結果 %3) を使い、モーションを合成し直しました。「編集 ▸ 元に戻す」で前のグラフに戻せます</translation>
    </message>
    <message>
        <source>Nothing to compose: open a database and draw a sketch</source>
        <translation>合成するものがありません: データベースを開いてスケッチを描いてください</translation>
    </message>
    <message>
        <source>Segment %1 has no matching clip yet: draw it, or wait for its search</source>
        <translation>セグメント %1 にはまだ一致するクリップがありません。描くか、検索が終わるのを待ってください</translation>
    </message>
    <message>
        <source>Cannot compose</source>
        <translation>合成できません</translation>
    </message>
    <message numerus="yes">
        <source>%1. %n note(s): %2</source>
        <translation>
            <numerusform>%1。注意 %n 件: %2</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ms::CompositionDocks</name>
    <message>
        <source>There is no composed motion to export</source>
        <translation>書き出せる合成モーションがありません</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>書き出しに失敗しました</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 を書き出しました</translation>
    </message>
    <message>
        <source>This graph was composed for an earlier sketch: it no longer matches the storyboard. Your edits stay until you generate again.</source>
        <translation>このグラフは前のスケッチに合わせて合成されたもので、今のストーリーボードとは一致しません。編集内容は、もう一度生成するまでそのまま残ります。</translation>
    </message>
    <message>
        <source>Generate Again</source>
        <translation>もう一度生成</translation>
    </message>
    <message>
        <source>The node graph no longer matches the sketch; it stays as it is until Compose ▸ Generate Motion</source>
        <translation>ノードグラフはスケッチと一致しなくなりました。「合成 ▸ モーションを生成」を実行するまでそのまま残ります</translation>
    </message>
    <message>
        <source>Choose a Character</source>
        <translation>キャラクターを選ぶ</translation>
    </message>
    <message>
        <source>Rigs (*.fbx *.glb *.gltf *.bvh *.dae);;All files (*)</source>
        <translation>リグ (*.fbx *.glb *.gltf *.bvh *.dae);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>Not a character</source>
        <translation>キャラクターにできません</translation>
    </message>
    <message>
        <source>Character: %1 (%2 bones); compositions are put on it</source>
        <translation>キャラクター: %1 (ボーン %2 本)。合成したモーションはこのキャラクターに載せます</translation>
    </message>
    <message>
        <source>Map the Joints…</source>
        <translation>関節の対応付け…</translation>
    </message>
</context>
<context>
    <name>ms::DatabaseBrowser</name>
    <message>
        <source>Every clip of the database; choose one to preview it, drag a key pose into the storyboard to search for it</source>
        <translation>データベースのすべてのクリップ。選ぶとプレビューし、キーポーズをストーリーボードにドラッグするとそのポーズで検索します</translation>
    </message>
    <message>
        <source>Filter clips</source>
        <translation>クリップを絞り込み</translation>
    </message>
    <message>
        <source>Clips whose name or label contains every word typed</source>
        <translation>入力したすべての語を名前かラベルに含むクリップ</translation>
    </message>
    <message>
        <source>Sort the clips by</source>
        <translation>クリップの並べ替え</translation>
    </message>
    <message>
        <source>Ascending or descending</source>
        <translation>昇順または降順</translation>
    </message>
    <message>
        <source>No database open (File ▸ Open Database)</source>
        <translation>データベースが開かれていません (ファイル ▸ データベースを開く)</translation>
    </message>
    <message numerus="yes">
        <source>%n clip(s)</source>
        <translation>
            <numerusform>クリップ %n 個</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n clip(s)</source>
        <translation>
            <numerusform>クリップ %n 個中 %1 個</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ms::DatabaseController</name>
    <message>
        <source>Cannot index the folder</source>
        <translation>フォルダーのインデックスを作成できません</translation>
    </message>
    <message>
        <source>Cannot open the database</source>
        <translation>データベースを開けません</translation>
    </message>
    <message>
        <source>%1: %L2 clips, %L3 could not be read%4</source>
        <translation>%1: クリップ %L2 個、読み込めなかったもの %L3 個%4</translation>
    </message>
    <message>
        <source> (indexing stopped)</source>
        <translation> (インデックス作成を中止)</translation>
    </message>
    <message>
        <source>%1: %L2 clips</source>
        <translation>%1: クリップ %L2 個</translation>
    </message>
    <message numerus="yes">
        <source>%L1 of %Ln clip(s) labelled</source>
        <translation>
            <numerusform>クリップ %Ln 個中 %L1 個にラベルあり</numerusform>
        </translation>
    </message>
    <message>
        <source>Open &amp;Database…</source>
        <translation>データベースを開く(&amp;D)…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>Recent Data&amp;bases</source>
        <translation>最近使ったデータベース(&amp;B)</translation>
    </message>
    <message>
        <source>Open Motion Database</source>
        <translation>モーションデータベースを開く</translation>
    </message>
    <message>
        <source>%1 (missing)</source>
        <translation>%1 (見つかりません)</translation>
    </message>
    <message>
        <source>This folder cannot be found</source>
        <translation>このフォルダーが見つかりません</translation>
    </message>
    <message>
        <source>Database missing</source>
        <translation>データベースが見つかりません</translation>
    </message>
    <message>
        <source>%1 is no longer there; it is removed from the recent databases.</source>
        <translation>%1 はもうありません。最近使ったデータベースから削除します。</translation>
    </message>
    <message>
        <source>Remove Missing Folders</source>
        <translation>見つからないフォルダーを削除</translation>
    </message>
    <message>
        <source>Clear Menu</source>
        <translation>履歴を消去</translation>
    </message>
    <message>
        <source>%1; labels taken from the file names (%2), which Settings changes</source>
        <translation>%1。ラベルはファイル名から付けました (%2)。設定で変更できます</translation>
    </message>
</context>
<context>
    <name>ms::DockLayout</name>
    <message>
        <source>Ctrl+%1</source>
        <translation>Ctrl+%1</translation>
    </message>
    <message>
        <source>Node Graph</source>
        <translation>ノードグラフ</translation>
    </message>
    <message>
        <source>Output</source>
        <translation>出力</translation>
    </message>
    <message>
        <source>Storyboard</source>
        <translation>ストーリーボード</translation>
    </message>
    <message>
        <source>Matching Clips</source>
        <translation>一致するクリップ</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>データベース</translation>
    </message>
    <message>
        <source>Motion Belt</source>
        <translation>モーションベルト</translation>
    </message>
    <message>
        <source>Floor Plan</source>
        <translation>フロアプラン</translation>
    </message>
</context>
<context>
    <name>ms::ExportDialog</name>
    <message>
        <source>Keep the travel on a root bone</source>
        <translation>移動量をルートボーンに残す</translation>
    </message>
    <message>
        <source>Export Composed Motion</source>
        <translation>合成したモーションを書き出す</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>参照…</translation>
    </message>
    <message>
        <source>As captured</source>
        <translation>収録したまま</translation>
    </message>
    <message>
        <source>Start at the origin, facing forward</source>
        <translation>原点から正面を向いて始める</translation>
    </message>
    <message>
        <source>In place (hips&apos; travel removed)</source>
        <translation>その場 (腰の移動を取り除く)</translation>
    </message>
    <message>
        <source>As the clips have them</source>
        <translation>クリップのまま</translation>
    </message>
    <message>
        <source>Centimetres</source>
        <translation>センチメートル</translation>
    </message>
    <message>
        <source>Metres</source>
        <translation>メートル</translation>
    </message>
    <message>
        <source>Y up (Maya, MotionBuilder, Unity)</source>
        <translation>Y 軸が上 (Maya、MotionBuilder、Unity)</translation>
    </message>
    <message>
        <source>Z up (Blender, 3ds Max, Unreal)</source>
        <translation>Z 軸が上 (Blender、3ds Max、Unreal)</translation>
    </message>
    <message>
        <source> fps</source>
        <translation> fps</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>ファイル:</translation>
    </message>
    <message>
        <source>Root motion:</source>
        <translation>ルートモーション:</translation>
    </message>
    <message>
        <source>Frame rate:</source>
        <translation>フレームレート:</translation>
    </message>
    <message>
        <source>to</source>
        <translation>〜</translation>
    </message>
    <message>
        <source>Frames:</source>
        <translation>フレーム:</translation>
    </message>
    <message>
        <source>Units:</source>
        <translation>単位:</translation>
    </message>
    <message>
        <source>FBX up axis:</source>
        <translation>FBX の上方向の軸:</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>書き出し</translation>
    </message>
    <message>
        <source>FBX (*.fbx);;BVH (*.bvh);;glTF binary (*.glb)</source>
        <translation>FBX (*.fbx);;BVH (*.bvh);;glTF バイナリ (*.glb)</translation>
    </message>
    <message>
        <source>glTF is always in metres.</source>
        <translation>glTF は常にメートル単位です。</translation>
    </message>
    <message>
        <source>Replace the file?</source>
        <translation>ファイルを置き換えますか?</translation>
    </message>
    <message>
        <source>%1 exists. Replace it?</source>
        <translation>%1 はすでにあります。置き換えますか?</translation>
    </message>
</context>
<context>
    <name>ms::FloorPlanView</name>
    <message>
        <source>Drag to draw the route the character walks; click the route to pin the current keyframe there</source>
        <translation>ドラッグでキャラクターが歩くルートを描きます。ルートをクリックすると現在のキーフレームをそこに固定します</translation>
    </message>
    <message>
        <source>origin</source>
        <translation>原点</translation>
    </message>
    <message>
        <source>x →   z ↓   grid 1 m</source>
        <translation>x →   z ↓   グリッド 1 m</translation>
    </message>
    <message>
        <source>start</source>
        <translation>スタート</translation>
    </message>
    <message>
        <source>Drag to draw the route the character walks, from where it starts. Then click the route to pin the current keyframe there.</source>
        <translation>キャラクターが歩くルートをスタート地点からドラッグで描いてください。次にルートをクリックすると、現在のキーフレームをそこに固定します。</translation>
    </message>
    <message>
        <source>Unpin keyframe %1</source>
        <translation>キーフレーム %1 の固定を外す</translation>
    </message>
    <message>
        <source>Clear the route</source>
        <translation>ルートを消す</translation>
    </message>
    <message>
        <source>Drag to draw the route the character walks; click the route to pin the current keyframe there, drag a pin to move it. The wheel zooms, the middle button pans, Home frames the route</source>
        <translation>ドラッグでキャラクターが歩くルートを描きます。ルートをクリックすると現在のキーフレームをそこに固定し、ピンをドラッグすると動かせます。ホイールで拡大縮小、中ボタンで移動、Home でルート全体を表示します</translation>
    </message>
    <message>
        <source>Frame the route</source>
        <translation>ルート全体を表示</translation>
    </message>
</context>
<context>
    <name>ms::GlSkeletonView</name>
    <message>
        <source>&amp;Reset View</source>
        <translation>ビューをリセット(&amp;R)</translation>
    </message>
    <message>
        <source>F&amp;ollow Root</source>
        <translation>ルートに追従(&amp;O)</translation>
    </message>
    <message>
        <source>Show &amp;Grid</source>
        <translation>グリッドを表示(&amp;G)</translation>
    </message>
    <message>
        <source>Open a motion file to see it here</source>
        <translation>モーションファイルを開くとここに表示されます</translation>
    </message>
    <message>
        <source>%1  frame %2 / %3</source>
        <translation>%1  フレーム %2 / %3</translation>
    </message>
    <message>
        <source>&amp;Frame All</source>
        <translation>全体を表示(&amp;F)</translation>
    </message>
</context>
<context>
    <name>ms::GlSkeletonViewport</name>
    <message>
        <source>&amp;Side by Side with Sketch</source>
        <translation>スケッチと並べて表示(&amp;S)</translation>
    </message>
    <message>
        <source>The selected keyframe&apos;s sketch beside the matched pose, seen as the sketch was read</source>
        <translation>選んだキーフレームのスケッチを、一致したポーズと並べて、スケッチを読み取ったときの向きで表示します</translation>
    </message>
    <message>
        <source>Play a matching clip of a drawn keyframe to compare the two; a clip opened or composed has no sketch</source>
        <translation>描いたキーフレームに一致するクリップを再生すると、両者を比べられます。開いたクリップや合成したモーションにはスケッチがありません</translation>
    </message>
</context>
<context>
    <name>ms::JointMappingDialog</name>
    <message>
        <source>Map the Joints of %1</source>
        <translation>%1 の関節の対応付け</translation>
    </message>
    <message>
        <source>Choose which of the rig&apos;s joints plays each joint of the body. The choice is saved beside the rig and used whenever it is.</source>
        <translation>体の各関節をリグのどの関節が受け持つかを選びます。選んだ内容はリグの隣に保存され、以後このリグを使うたびに適用されます。</translation>
    </message>
    <message>
        <source>Choose a joint for %1.</source>
        <translation>%1 の関節を選んでください。</translation>
    </message>
</context>
<context>
    <name>ms::KeyframeTimeline</name>
    <message>
        <source>The keyframes on the sketch&apos;s timeline: click one to draw it, drag it sideways to change when it happens (Shift: without snapping)</source>
        <translation>スケッチのタイムライン上のキーフレーム。クリックするとそのキーフレームに描け、左右にドラッグすると時刻を変更できます (Shift: スナップなし)</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
</context>
<context>
    <name>ms::MainWindow</name>
    <message>
        <source>MotionSketch</source>
        <translation>MotionSketch</translation>
    </message>
    <message>
        <source>Open a motion database (File ▸ Open Database), then draw a stick figure in the storyboard or drop a clip&apos;s pose on it</source>
        <translation>モーションデータベースを開き (ファイル ▸ データベースを開く)、ストーリーボードに棒人間を描くか、クリップのポーズをドロップしてください</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <source>Se&amp;ttings…</source>
        <translation>設定(&amp;T)…</translation>
    </message>
    <message>
        <source>Ctrl+,</source>
        <translation>Ctrl+,</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>終了(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>編集(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>元に戻す(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>やり直し(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Find Clip…</source>
        <translation>クリップを検索(&amp;F)…</translation>
    </message>
    <message>
        <source>&amp;Storyboard</source>
        <translation>ストーリーボード(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;New Keyframe</source>
        <translation>新しいキーフレーム(&amp;N)</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>&amp;Duplicate Keyframe</source>
        <translation>キーフレームを複製(&amp;D)</translation>
    </message>
    <message>
        <source>Ctrl+D</source>
        <translation>Ctrl+D</translation>
    </message>
    <message>
        <source>&amp;Remove Keyframe</source>
        <translation>キーフレームを削除(&amp;R)</translation>
    </message>
    <message>
        <source>Ctrl+Del</source>
        <translation>Ctrl+Del</translation>
    </message>
    <message>
        <source>Ne&amp;xt Keyframe</source>
        <translation>次のキーフレーム(&amp;X)</translation>
    </message>
    <message>
        <source>Alt+Right</source>
        <translation>Alt+Right</translation>
    </message>
    <message>
        <source>&amp;Previous Keyframe</source>
        <translation>前のキーフレーム(&amp;P)</translation>
    </message>
    <message>
        <source>Alt+Left</source>
        <translation>Alt+Left</translation>
    </message>
    <message>
        <source>&amp;Search Now</source>
        <translation>今すぐ検索(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Compose</source>
        <translation>合成(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Generate Motion</source>
        <translation>モーションを生成(&amp;G)</translation>
    </message>
    <message>
        <source>Ctrl+G</source>
        <translation>Ctrl+G</translation>
    </message>
    <message>
        <source>A clip per segment (the one you chose, or the best fit), blended one into the next</source>
        <translation>セグメントごとに 1 つのクリップ (選んだもの、または最も合うもの) をブレンドでつなぎます</translation>
    </message>
    <message>
        <source>&amp;Export Composed Motion…</source>
        <translation>合成したモーションの書き出し(&amp;E)…</translation>
    </message>
    <message>
        <source>&amp;Playback</source>
        <translation>再生(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Reset Layout</source>
        <translation>レイアウトをリセット(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>ヘルプ(&amp;H)</translation>
    </message>
    <message>
        <source>Open the &amp;Demo Library</source>
        <translation>デモライブラリを開く(&amp;D)</translation>
    </message>
    <message>
        <source>Try the &amp;Sample Sketch</source>
        <translation>サンプルスケッチを試す(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>キーボードショートカット(&amp;K)</translation>
    </message>
    <message>
        <source>&amp;About MotionSketch</source>
        <translation>MotionSketch について(&amp;A)</translation>
    </message>
    <message>
        <source>Settings saved</source>
        <translation>設定を保存しました</translation>
    </message>
    <message>
        <source>Panels back in their places</source>
        <translation>パネルを元の位置に戻しました</translation>
    </message>
    <message>
        <source>%1 — MotionSketch</source>
        <translation>%1 — MotionSketch</translation>
    </message>
    <message>
        <source>composed</source>
        <translation>合成結果</translation>
    </message>
    <message>
        <source>Composed motion</source>
        <translation>合成したモーション</translation>
    </message>
    <message>
        <source>%1 (missing)</source>
        <translation>%1 (見つかりません)</translation>
    </message>
    <message>
        <source>Clear Menu</source>
        <translation>履歴を消去</translation>
    </message>
    <message>
        <source>About MotionSketch</source>
        <translation>MotionSketch について</translation>
    </message>
    <message>
        <source>&lt;b&gt;MotionSketch %1&lt;/b&gt;&lt;p&gt;Draw a few stick-figure keyframes, find matching motion capture, and assemble it into new motion. After Kaihara, Taki, Saito and Nakajima, &lt;i&gt;Motion Data Generation from Database Using Sketch Interface&lt;/i&gt;, and Yasuda et al.&apos;s Motion Belts.&lt;/p&gt;&lt;p&gt;Built with Qt %2 (running on Qt %3).&lt;/p&gt;&lt;p&gt;MotionSketch is free software under the MIT licence. Qt is used under the LGPL v3. Motion databases keep their own licences: the Bandai Namco Research datasets are CC BY-NC 4.0, for non-commercial use only.&lt;/p&gt;</source>
        <translation>&lt;b&gt;MotionSketch %1&lt;/b&gt;&lt;p&gt;棒人間のキーフレームを何枚か描くと、一致するモーションキャプチャを見つけ、新しいモーションに組み立てます。貝原・瀧・齋藤・中嶋「スケッチインタフェースを用いたデータベースからのモーションデータ生成」(&lt;i&gt;Motion Data Generation from Database Using Sketch Interface&lt;/i&gt;) と、安田らの Motion Belts に基づいています。&lt;/p&gt;&lt;p&gt;Qt %2 でビルド (Qt %3 で実行中)。&lt;/p&gt;&lt;p&gt;MotionSketch は MIT ライセンスのフリーソフトウェアです。Qt は LGPL v3 のもとで使用しています。モーションデータベースにはそれぞれのライセンスがあります: バンダイナムコ研究所のデータセットは CC BY-NC 4.0 で、非商用に限り使用できます。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>The demo library cannot be made: %1</source>
        <translation>デモライブラリを作成できません: %1</translation>
    </message>
    <message>
        <source>A sample sketch, a walk then a punch, searched over the demo library: choose a clip to play it, draw your own keyframes, or open your motion database (File ▸ Open Database)</source>
        <translation>サンプルスケッチ (歩いてからパンチ) でデモライブラリを検索しました。クリップを選ぶと再生します。自分でキーフレームを描いたり、お手持ちのモーションデータベースを開いたり (ファイル ▸ データベースを開く) してみてください</translation>
    </message>
    <message>
        <source>Needs the OpenGL 3D view; this one is drawn without it (%1)</source>
        <translation>OpenGL の 3D ビューが必要です。このビューは OpenGL なしで描いています (%1)</translation>
    </message>
    <message>
        <source>&amp;Character…</source>
        <translation>キャラクター(&amp;C)…</translation>
    </message>
    <message>
        <source>The rig found motions are put on: any humanoid FBX, glTF, BVH or Collada file</source>
        <translation>見つけたモーションを載せるリグ: 人型の FBX、glTF、BVH、Collada ファイル</translation>
    </message>
    <message>
        <source>Play and export the clips on their own skeleton</source>
        <translation>クリップ自身のスケルトンで再生・書き出しする</translation>
    </message>
    <message>
        <source>Recent C&amp;haracters</source>
        <translation>最近使ったキャラクター(&amp;H)</translation>
    </message>
    <message>
        <source>This file cannot be found</source>
        <translation>このファイルが見つかりません</translation>
    </message>
    <message>
        <source>Character missing</source>
        <translation>キャラクターが見つかりません</translation>
    </message>
    <message>
        <source>%1 is no longer there; it is removed from the recent characters.</source>
        <translation>%1 はもうありません。最近使ったキャラクターから削除します。</translation>
    </message>
    <message>
        <source>Remove Missing Files</source>
        <translation>見つからないファイルを削除</translation>
    </message>
    <message>
        <source>&amp;Without a Character</source>
        <translation>キャラクターなし(&amp;W)</translation>
    </message>
</context>
<context>
    <name>ms::MotionBeltWidget</name>
    <message>
        <source>frame %1 (%L2 s)</source>
        <translation>フレーム %1 (%L2 秒)</translation>
    </message>
    <message>
        <source>Key pose %1 of %2, %3; click to go there, drag it out to the storyboard to search for it</source>
        <translation>キーポーズ %1 / %2、%3。クリックでそこへ移動、ストーリーボードへドラッグするとそのポーズで検索します</translation>
    </message>
    <message>
        <source>Time in &amp;Seconds</source>
        <translation>時間を秒で表示(&amp;S)</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>拡大(&amp;I)</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>縮小(&amp;O)</translation>
    </message>
    <message>
        <source>&amp;Fit Clip</source>
        <translation>クリップ全体に合わせる(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Clear Selection</source>
        <translation>選択を解除(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Use Frame %1 as Keyframe</source>
        <translation>フレーム %1 をキーフレームにする(&amp;U)</translation>
    </message>
    <message>
        <source>%1s</source>
        <translation>%1秒</translation>
    </message>
    <message>
        <source>%1s %2f</source>
        <translation>%1秒 %2f</translation>
    </message>
    <message>
        <source>Choose a matching clip or open a motion to see its Motion Belt</source>
        <translation>一致するクリップを選ぶかモーションを開くと、モーションベルトが表示されます</translation>
    </message>
</context>
<context>
    <name>ms::MotionLibraryModel</name>
    <message>
        <source>Name</source>
        <translation>名前</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>ラベル</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>長さ</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>フレーム数</translation>
    </message>
    <message>
        <source>FPS</source>
        <translation>FPS</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>パス</translation>
    </message>
    <message>
        <source>%1 (take %2)</source>
        <translation>%1 (テイク %2)</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1%2
%3 s · %4 frames · %5 fps</source>
        <translation>%1%2
%3 秒 · %4 フレーム · %5 fps</translation>
    </message>
    <message>
        <source>  [%1]</source>
        <translation>  [%1]</translation>
    </message>
</context>
<context>
    <name>ms::NodeEditor</name>
    <message>
        <source>Add a %1 node</source>
        <translation>%1 ノードを追加</translation>
    </message>
    <message>
        <source>Waits on node %1: %2</source>
        <translation>ノード %1 待ち: %2</translation>
    </message>
    <message>
        <source>waits on node %1</source>
        <translation>ノード %1 待ち</translation>
    </message>
    <message>
        <source>Cannot connect: %1</source>
        <translation>接続できません: %1</translation>
    </message>
    <message>
        <source>&amp;Add</source>
        <translation>追加(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation>削除(&amp;D)</translation>
    </message>
    <message>
        <source>Select &amp;All</source>
        <translation>すべて選択(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Frame All</source>
        <translation>全体を表示(&amp;F)</translation>
    </message>
    <message>
        <source>Reconnect nodes</source>
        <translation>ノードを再接続</translation>
    </message>
    <message>
        <source>%1 frames, %2 s</source>
        <translation>%1 フレーム、%2 秒</translation>
    </message>
    <message>
        <source>Being evaluated</source>
        <translation>評価中</translation>
    </message>
    <message>
        <source>evaluating…</source>
        <translation>評価中…</translation>
    </message>
    <message>
        <source>not evaluated</source>
        <translation>未評価</translation>
    </message>
</context>
<context>
    <name>ms::NodeEditorPanel</name>
    <message>
        <source>Add:</source>
        <translation>追加:</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>元に戻す</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>やり直し</translation>
    </message>
    <message>
        <source>Frame All</source>
        <translation>全体を表示</translation>
    </message>
    <message>
        <source>Show the whole graph (Home)</source>
        <translation>グラフ全体を表示 (Home)</translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation>元に戻す: %1</translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation>やり直し: %1</translation>
    </message>
</context>
<context>
    <name>ms::NodeInspector</name>
    <message>
        <source>Select a node to edit its parameters.</source>
        <translation>ノードを選ぶとパラメーターを編集できます。</translation>
    </message>
    <message>
        <source>last frame</source>
        <translation>最後のフレーム</translation>
    </message>
    <message>
        <source>a motion file or database clip</source>
        <translation>モーションファイルまたはデータベースのクリップ</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Choose a motion file</source>
        <translation>モーションファイルを選ぶ</translation>
    </message>
    <message>
        <source>frames per junction, e.g. 10, 12</source>
        <translation>つなぎ目ごとのフレーム数 (例: 10, 12)</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a whole number</source>
        <translation>「%1」は整数ではありません</translation>
    </message>
    <message>
        <source>%1 node #%2</source>
        <translation>%1 ノード #%2</translation>
    </message>
    <message>
        <source>This node has no parameters.</source>
        <translation>このノードにはパラメーターがありません。</translation>
    </message>
    <message>
        <source>Refused: </source>
        <translation>拒否されました: </translation>
    </message>
    <message>
        <source>Does not evaluate</source>
        <translation>評価できません</translation>
    </message>
    <message>
        <source>Waits on node %1</source>
        <translation>ノード %1 待ち</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>拒否されました: %1</translation>
    </message>
    <message>
        <source>Choose a Motion Clip</source>
        <translation>モーションクリップを選ぶ</translation>
    </message>
    <message>
        <source>Motion files (*.bvh *.amc *.fbx *.glb *.gltf *.dae);;All files (*)</source>
        <translation>モーションファイル (*.bvh *.amc *.fbx *.glb *.gltf *.dae);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>Makes %1 frames (%2 s at %3 fps)</source>
        <translation>%1 フレームを生成 (%3 fps で %2 秒)</translation>
    </message>
    <message>
        <source>Being evaluated…</source>
        <translation>評価中…</translation>
    </message>
    <message>
        <source>Not evaluated</source>
        <translation>未評価</translation>
    </message>
    <message>
        <source>as captured</source>
        <translation>収録どおり</translation>
    </message>
    <message>
        <source>%</source>
        <translation>%</translation>
    </message>
    <message numerus="yes">
        <source>%n drawn pose(s), from the sketch</source>
        <translation>
            <numerusform>描いたポーズ %n 個 (スケッチから)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n point(s), %1 m long, from the sketch&apos;s floor plan</source>
        <translation>
            <numerusform>%n 点、長さ %1 m(スケッチのフロアプランから)</numerusform>
        </translation>
    </message>
    <message>
        <source>%1%</source>
        <translation>%1%</translation>
    </message>
    <message>
        <source>none</source>
        <translation>なし</translation>
    </message>
    <message>
        <source>whole numbers, e.g. 0, 3</source>
        <translation>整数(例: 0, 3)</translation>
    </message>
</context>
<context>
    <name>ms::OutputTimeline</name>
    <message>
        <source>%1  #%2</source>
        <translation>%1  #%2</translation>
    </message>
    <message>
        <source>clip</source>
        <translation>クリップ</translation>
    </message>
    <message>
        <source>No output: %1</source>
        <translation>出力なし: %1</translation>
    </message>
    <message>
        <source>No motion graph</source>
        <translation>モーショングラフがありません</translation>
    </message>
    <message>
        <source>Output: %1 frames, %2 s · clips: %3 · blends: %4</source>
        <translation>出力: %1 フレーム、%2 秒 · クリップ: %3 · ブレンド: %4</translation>
    </message>
    <message>
        <source>the graph has no Output node</source>
        <translation>グラフに出力ノードがありません</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Evaluate</source>
        <translation>評価</translation>
    </message>
    <message>
        <source>Stop evaluating the graph; edits start it again</source>
        <translation>グラフの評価を停止します。編集すると再開します</translation>
    </message>
    <message>
        <source>Evaluate the graph again</source>
        <translation>グラフをもう一度評価します</translation>
    </message>
    <message>
        <source>Evaluating the graph… %1 of %2 nodes</source>
        <translation>グラフを評価中… ノード %2 個中 %1 個</translation>
    </message>
    <message>
        <source>Evaluating the graph…</source>
        <translation>グラフを評価中…</translation>
    </message>
    <message>
        <source>Not evaluated: the output is not up to date with the graph</source>
        <translation>未評価: 出力にグラフの最新の状態が反映されていません</translation>
    </message>
    <message>
        <source>Follow &amp;Drawing</source>
        <translation>絵に追従(&amp;D)</translation>
    </message>
    <message>
        <source>0% (as captured)</source>
        <translation>0% (収録どおり)</translation>
    </message>
    <message>
        <source>%1%</source>
        <translation>%1%</translation>
    </message>
    <message>
        <source>This Warp has no drawn poses: Generate again from the sketch</source>
        <translation>このワープには描いたポーズがありません。スケッチからもう一度生成してください</translation>
    </message>
    <message>
        <source>Follow &amp;Timing</source>
        <translation>タイミングに追従(&amp;T)</translation>
    </message>
</context>
<context>
    <name>ms::PoseWarp</name>
    <message>
        <source>%1 keys need as many drawings, not %2</source>
        <translation>キーが %1 個なので、絵も同じ数だけ必要です (%2 個あります)</translation>
    </message>
    <message>
        <source>key %1 (frame %2) is not a later frame of the clip</source>
        <translation>キー %1 (フレーム %2) がクリップ内で前のキーより後のフレームになっていません</translation>
    </message>
</context>
<context>
    <name>ms::ProjectController</name>
    <message>
        <source>&amp;New Project</source>
        <translation>新規プロジェクト(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Open Project…</source>
        <translation>プロジェクトを開く(&amp;O)…</translation>
    </message>
    <message>
        <source>Ctrl+Alt+O</source>
        <translation>Ctrl+Alt+O</translation>
    </message>
    <message>
        <source>Open Project</source>
        <translation>プロジェクトを開く</translation>
    </message>
    <message>
        <source>MotionSketch projects (*.msproj);;All files (*)</source>
        <translation>MotionSketch プロジェクト (*.msproj);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>Save &amp;Project</source>
        <translation>プロジェクトを保存(&amp;P)</translation>
    </message>
    <message>
        <source>Save Project As…</source>
        <translation>プロジェクトに名前を付けて保存…</translation>
    </message>
    <message>
        <source>Ctrl+Alt+S</source>
        <translation>Ctrl+Alt+S</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>無題</translation>
    </message>
    <message>
        <source>%1[*] — %2</source>
        <translation>%1[*] — %2</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存の変更</translation>
    </message>
    <message>
        <source>%1 has changes that are not saved.</source>
        <translation>%1 には保存されていない変更があります。</translation>
    </message>
    <message>
        <source>Save them before closing the project?</source>
        <translation>プロジェクトを閉じる前に保存しますか?</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation>プロジェクトを開けません</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 を開きました</translation>
    </message>
    <message>
        <source>Database moved</source>
        <translation>データベースが移動されました</translation>
    </message>
    <message>
        <source>The project&apos;s motion database is no longer at %1. Choose the folder it is in now.</source>
        <translation>プロジェクトのモーションデータベースが %1 にありません。現在の場所のフォルダーを選んでください。</translation>
    </message>
    <message>
        <source>Where Is the Database?</source>
        <translation>データベースの場所</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>プロジェクトを保存</translation>
    </message>
    <message>
        <source>MotionSketch projects (*.msproj)</source>
        <translation>MotionSketch プロジェクト (*.msproj)</translation>
    </message>
    <message>
        <source>Cannot save project</source>
        <translation>プロジェクトを保存できません</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 を保存しました</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>自動保存に失敗しました: %1</translation>
    </message>
    <message>
        <source>an untitled project</source>
        <translation>無題のプロジェクト</translation>
    </message>
    <message>
        <source>Restore Project</source>
        <translation>プロジェクトの復元</translation>
    </message>
    <message>
        <source>MotionSketch closed unexpectedly while %1 was open.</source>
        <translation>%1 を開いている間に MotionSketch が予期せず終了しました。</translation>
    </message>
    <message>
        <source>Restore the changes autosaved at %1, or discard them?</source>
        <translation>%1 に自動保存された変更を復元しますか、それとも破棄しますか?</translation>
    </message>
    <message>
        <source>Restore</source>
        <translation>復元</translation>
    </message>
    <message>
        <source>Discard</source>
        <translation>破棄</translation>
    </message>
    <message>
        <source>Cannot restore project</source>
        <translation>プロジェクトを復元できません</translation>
    </message>
    <message>
        <source>Restored %1</source>
        <translation>%1 を復元しました</translation>
    </message>
    <message>
        <source>Open &amp;Recent Project</source>
        <translation>最近使ったプロジェクト(&amp;R)</translation>
    </message>
    <message>
        <source>%1 (missing)</source>
        <translation>%1 (見つかりません)</translation>
    </message>
    <message>
        <source>This project file cannot be found</source>
        <translation>このプロジェクトファイルが見つかりません</translation>
    </message>
    <message>
        <source>Project missing</source>
        <translation>プロジェクトが見つかりません</translation>
    </message>
    <message>
        <source>%1 is no longer there; it is removed from the recent projects.</source>
        <translation>%1 はもうありません。最近使ったプロジェクトから削除します。</translation>
    </message>
    <message>
        <source>Remove Missing Projects</source>
        <translation>見つからないプロジェクトを削除</translation>
    </message>
    <message>
        <source>The project&apos;s character cannot be used: %1</source>
        <translation>プロジェクトのキャラクターを使えません: %1</translation>
    </message>
    <message>
        <source>Clear Menu</source>
        <translation>履歴を消去</translation>
    </message>
</context>
<context>
    <name>ms::ResultsPanel</name>
    <message>
        <source>Each segment of the storyboard has its own matching clips</source>
        <translation>ストーリーボードのセグメントごとに一致するクリップがあります</translation>
    </message>
    <message>
        <source>Clips matching the segment, best first; choose one to play its matched part, drag a key pose into the storyboard</source>
        <translation>セグメントに一致するクリップ (よく合う順)。選ぶと一致した部分を再生し、キーポーズはストーリーボードにドラッグできます</translation>
    </message>
</context>
<context>
    <name>ms::SearchResultsModel</name>
    <message>
        <source>Rank</source>
        <translation>順位</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>名前</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>ラベル</translation>
    </message>
    <message>
        <source>Cost</source>
        <translation>コスト</translation>
    </message>
    <message>
        <source>Matched frames</source>
        <translation>一致フレーム</translation>
    </message>
    <message>
        <source>%1–%2</source>
        <translation>%1–%2</translation>
    </message>
    <message>
        <source>%1. %2%3
cost %4 · frames %5</source>
        <translation>%1. %2%3
コスト %4 · フレーム %5</translation>
    </message>
    <message>
        <source>  [%1]</source>
        <translation>  [%1]</translation>
    </message>
</context>
<context>
    <name>ms::SegmentsModel</name>
    <message>
        <source>Segment %1</source>
        <translation>セグメント %1</translation>
    </message>
    <message>
        <source>Segment %1: keyframe %2</source>
        <translation>セグメント %1: キーフレーム %2</translation>
    </message>
    <message>
        <source>Segment %1: keyframes %2–%3</source>
        <translation>セグメント %1: キーフレーム %2–%3</translation>
    </message>
    <message numerus="yes">
        <source>%n matching clip(s)</source>
        <translation>
            <numerusform>一致するクリップ %n 個</numerusform>
        </translation>
    </message>
    <message>
        <source>Not searched yet</source>
        <translation>まだ検索していません</translation>
    </message>
</context>
<context>
    <name>ms::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation>設定</translation>
    </message>
    <message>
        <source>How many matching clips each segment&apos;s search lists</source>
        <translation>各セグメントの検索で一覧にする一致クリップの数</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Height of the Motion Belts in the result and database lists</source>
        <translation>検索結果とデータベースの一覧に出すモーションベルトの高さ</translation>
    </message>
    <message>
        <source>From 0 (as files and the search JSON count)</source>
        <translation>0 始まり (ファイルや検索 JSON と同じ)</translation>
    </message>
    <message>
        <source>From 1</source>
        <translation>1 始まり</translation>
    </message>
    <message>
        <source>How frames are numbered everywhere in the window</source>
        <translation>ウィンドウ全体でのフレーム番号の数え方</translation>
    </message>
    <message>
        <source>System</source>
        <translation>システム</translation>
    </message>
    <message>
        <source>The language of the window; System follows the computer&apos;s</source>
        <translation>ウィンドウの言語。「システム」はコンピューターの設定に従います</translation>
    </message>
    <message>
        <source>Matching clips per segment:</source>
        <translation>セグメントごとの一致クリップ数:</translation>
    </message>
    <message>
        <source>Motion Belt size in lists:</source>
        <translation>一覧のモーションベルトの大きさ:</translation>
    </message>
    <message>
        <source>Number frames:</source>
        <translation>フレーム番号の付け方:</translation>
    </message>
    <message>
        <source>Language:</source>
        <translation>言語:</translation>
    </message>
    <message>
        <source>A regular expression on each file name of %1; its group &quot;label&quot; (or its first group) is the clip&apos;s label. Files it does not match take the label of a clip.json beside them.</source>
        <translation>%1 の各ファイル名に当てる正規表現です。グループ「label」(なければ最初のグループ) がクリップのラベルになります。一致しないファイルは、隣にある clip.json のラベルを使います。</translation>
    </message>
    <message>
        <source>Labels of %1:</source>
        <translation>%1 のラベル:</translation>
    </message>
    <message>
        <source>Not a valid pattern: %1</source>
        <translation>正しいパターンではありません: %1</translation>
    </message>
    <message numerus="yes">
        <source>%L1 of %Ln file(s) get a label</source>
        <translation>
            <numerusform>ファイル %Ln 個中 %L1 個にラベルが付きます</numerusform>
        </translation>
    </message>
    <message>
        <source> (%1 → %2)</source>
        <translation> (%1 → %2)</translation>
    </message>
    <message>
        <source>e.g. %1 (empty: clip.json only)</source>
        <translation>例: %1 (空欄: clip.json のみ)</translation>
    </message>
</context>
<context>
    <name>ms::ShortcutsDialog</name>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>キーボードショートカット</translation>
    </message>
    <message>
        <source>Where</source>
        <translation>場所</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>コマンド</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>キー</translation>
    </message>
    <message>
        <source>Sketch canvas</source>
        <translation>スケッチキャンバス</translation>
    </message>
    <message>
        <source>Draw / erase / move joints</source>
        <translation>ペン / 消しゴム / 関節を調整</translation>
    </message>
    <message>
        <source>B / E / J</source>
        <translation>B / E / J</translation>
    </message>
    <message>
        <source>Left-limb pen</source>
        <translation>左手足用ペン</translation>
    </message>
    <message>
        <source>L</source>
        <translation>L</translation>
    </message>
    <message>
        <source>Erase a stroke</source>
        <translation>ストロークを消す</translation>
    </message>
    <message>
        <source>Right button</source>
        <translation>右ボタン</translation>
    </message>
    <message>
        <source>Motion Belt</source>
        <translation>モーションベルト</translation>
    </message>
    <message>
        <source>Step the playhead</source>
        <translation>再生ヘッドを 1 フレーム移動</translation>
    </message>
    <message>
        <source>Left / Right</source>
        <translation>← / →</translation>
    </message>
    <message>
        <source>Previous / next key pose</source>
        <translation>前 / 次のキーポーズ</translation>
    </message>
    <message>
        <source>Ctrl+Left / Ctrl+Right</source>
        <translation>Ctrl+← / Ctrl+→</translation>
    </message>
    <message>
        <source>Extend the selection</source>
        <translation>選択範囲を広げる</translation>
    </message>
    <message>
        <source>Shift+Left / Shift+Right</source>
        <translation>Shift+← / Shift+→</translation>
    </message>
    <message>
        <source>Zoom in / out / fit</source>
        <translation>拡大 / 縮小 / 全体表示</translation>
    </message>
    <message>
        <source>+ / - / 0</source>
        <translation>+ / - / 0</translation>
    </message>
    <message>
        <source>Zoom around the cursor</source>
        <translation>カーソルを中心に拡大縮小</translation>
    </message>
    <message>
        <source>Ctrl+Wheel</source>
        <translation>Ctrl+ホイール</translation>
    </message>
    <message>
        <source>Node Graph</source>
        <translation>ノードグラフ</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>ホイール</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>パン</translation>
    </message>
    <message>
        <source>Middle button, Space+drag, touchpad scroll</source>
        <translation>中ボタン、Space+ドラッグ、タッチパッドのスクロール</translation>
    </message>
    <message>
        <source>Frame all nodes</source>
        <translation>すべてのノードを表示</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Home</translation>
    </message>
</context>
<context>
    <name>ms::SkeletonView</name>
    <message>
        <source>Open a motion file to see it here</source>
        <translation>モーションファイルを開くとここに表示されます</translation>
    </message>
    <message>
        <source>%1  frame %2 / %3</source>
        <translation>%1  フレーム %2 / %3</translation>
    </message>
</context>
<context>
    <name>ms::SketchCanvas</name>
    <message>
        <source>head</source>
        <translation>頭</translation>
    </message>
    <message>
        <source>neck</source>
        <translation>首</translation>
    </message>
    <message>
        <source>pelvis</source>
        <translation>骨盤</translation>
    </message>
    <message>
        <source>shoulder</source>
        <translation>肩</translation>
    </message>
    <message>
        <source>elbow</source>
        <translation>肘</translation>
    </message>
    <message>
        <source>wrist</source>
        <translation>手首</translation>
    </message>
    <message>
        <source>hip</source>
        <translation>股関節</translation>
    </message>
    <message>
        <source>knee</source>
        <translation>膝</translation>
    </message>
    <message>
        <source>ankle</source>
        <translation>足首</translation>
    </message>
    <message>
        <source>left %1</source>
        <translation>左%1</translation>
    </message>
    <message>
        <source>right %1</source>
        <translation>右%1</translation>
    </message>
    <message>
        <source>Draw</source>
        <translation>ペン</translation>
    </message>
    <message>
        <source>Draw strokes</source>
        <translation>ストロークを描きます</translation>
    </message>
    <message>
        <source>Erase</source>
        <translation>消しゴム</translation>
    </message>
    <message>
        <source>Erase the stroke under the cursor (also: right button)</source>
        <translation>カーソルの下のストロークを消します (右ボタンでも可)</translation>
    </message>
    <message>
        <source>Adjust joints</source>
        <translation>関節を調整</translation>
    </message>
    <message>
        <source>Drag a recognised joint into place</source>
        <translation>認識された関節をドラッグして位置を直します</translation>
    </message>
    <message>
        <source>Left-limb pen</source>
        <translation>左手足用ペン</translation>
    </message>
    <message>
        <source>Draw the figure&apos;s left arm and leg with this pen, so that left and right are known</source>
        <translation>このペンで人物の左腕と左脚を描くと、左右が区別できます</translation>
    </message>
    <message>
        <source>Clear drawing</source>
        <translation>絵を消去</translation>
    </message>
    <message>
        <source>Reset joints</source>
        <translation>関節をリセット</translation>
    </message>
    <message>
        <source>Forget the joints placed by hand and read the drawing again</source>
        <translation>手で置いた関節を取り消し、絵を読み取り直します</translation>
    </message>
    <message>
        <source>Joints placed by hand: reset joints to read the drawing again</source>
        <translation>関節は手で配置されています。絵を読み取り直すには「関節をリセット」を使ってください</translation>
    </message>
    <message>
        <source>Not read as a stick figure: %1</source>
        <translation>棒人間として読み取れません: %1</translation>
    </message>
    <message>
        <source>Move %1</source>
        <translation>%1 を移動</translation>
    </message>
    <message>
        <source>Draw a stick figure: head, body, arms and legs</source>
        <translation>棒人間を描いてください: 頭、胴体、腕、脚</translation>
    </message>
    <message>
        <source>Any limb</source>
        <translation>手足を問わない</translation>
    </message>
    <message>
        <source>Limbs the search leaves out, drawn or not: whatever they do matches</source>
        <translation>検索で考慮しない手足です。描いたかどうかに関係なく、どんな動きでも一致とみなします</translation>
    </message>
    <message>
        <source>Left arm (blue)</source>
        <translation>左腕 (青)</translation>
    </message>
    <message>
        <source>Right arm (red)</source>
        <translation>右腕 (赤)</translation>
    </message>
    <message>
        <source>Legs</source>
        <translation>脚</translation>
    </message>
    <message>
        <source>Partial figure: %1</source>
        <translation>部分的な棒人間: %1</translation>
    </message>
    <message>
        <source>Mark limbs as any</source>
        <translation>問わない手足を設定</translation>
    </message>
    <message>
        <source>Trail</source>
        <translation>軌跡</translation>
    </message>
    <message>
        <source>Draw how a hand, a foot or the pelvis moves: start the stroke on that joint and draw the way it goes (a walk&apos;s route, a hand&apos;s sweep)</source>
        <translation>手・足・骨盤の動きを描きます: その関節からストロークを始め、動く方向へ描いてください (歩く道筋、手の振り)</translation>
    </message>
    <message>
        <source>A trail starts on a hand, a foot or the pelvis: draw it from one of them</source>
        <translation>軌跡は手・足・骨盤から始まります: そのどれかから描いてください</translation>
    </message>
    <message>
        <source>Draw the figure first: a trail leaves one of its hands, feet or its pelvis</source>
        <translation>先に人物を描いてください: 軌跡はその手・足・骨盤から出ます</translation>
    </message>
    <message>
        <source>Draw trail of %1</source>
        <translation>%1 の軌跡を描く</translation>
    </message>
    <message>
        <source>Erase trail of %1</source>
        <translation>%1 の軌跡を消す</translation>
    </message>
</context>
<context>
    <name>ms::SketchPoseView</name>
    <message>
        <source>No sketch for this pose</source>
        <translation>このポーズのスケッチはありません</translation>
    </message>
    <message>
        <source>Sketch</source>
        <translation>スケッチ</translation>
    </message>
    <message>
        <source>%1 · read from yaw %2°, pitch %3°</source>
        <translation>%1 · ヨー %2°、ピッチ %3° から読み取り</translation>
    </message>
</context>
<context>
    <name>ms::SketchSearch</name>
    <message>
        <source>Open a motion database to search (File ▸ Open Database)</source>
        <translation>検索するにはモーションデータベースを開いてください (ファイル ▸ データベースを開く)</translation>
    </message>
    <message>
        <source>Draw a stick figure to search</source>
        <translation>検索するには棒人間を描いてください</translation>
    </message>
    <message>
        <source>keyframe %1: %2</source>
        <translation>キーフレーム %1: %2</translation>
    </message>
</context>
<context>
    <name>ms::StoryboardController</name>
    <message>
        <source>Cannot open sketch</source>
        <translation>スケッチを開けません</translation>
    </message>
    <message>
        <source>Cannot use this pose</source>
        <translation>このポーズは使えません</translation>
    </message>
    <message>
        <source>Pose of %1, frame %2</source>
        <translation>%1 のポーズ、フレーム %2</translation>
    </message>
    <message>
        <source>Keyframe %1 is the pose of %2 at frame %3: edit it like a drawing, the search follows</source>
        <translation>キーフレーム %1 は %2 のフレーム %3 のポーズです。絵と同じように編集でき、検索も追従します</translation>
    </message>
    <message>
        <source>Open &amp;Sketch…</source>
        <translation>スケッチを開く(&amp;S)…</translation>
    </message>
    <message>
        <source>Save Sketch &amp;As…</source>
        <translation>スケッチに名前を付けて保存(&amp;A)…</translation>
    </message>
    <message>
        <source>Open Sketch</source>
        <translation>スケッチを開く</translation>
    </message>
    <message>
        <source>Sketches (*.json);;All files (*)</source>
        <translation>スケッチ (*.json);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>Save Sketch</source>
        <translation>スケッチを保存</translation>
    </message>
    <message>
        <source>Sketches (*.json)</source>
        <translation>スケッチ (*.json)</translation>
    </message>
    <message>
        <source>Cannot save sketch</source>
        <translation>スケッチを保存できません</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 を保存しました</translation>
    </message>
</context>
<context>
    <name>ms::StoryboardPanel</name>
    <message>
        <source>New segment</source>
        <translation>新しいセグメント</translation>
    </message>
    <message>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <source>When this keyframe happens: the spacing of keyframes is the timing the search looks for</source>
        <translation>このキーフレームの時刻。キーフレームの間隔が、検索で探すタイミングになります</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>追加</translation>
    </message>
    <message>
        <source>Add a keyframe after the last one</source>
        <translation>最後のキーフレームの後に追加します</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>複製</translation>
    </message>
    <message>
        <source>Copy this keyframe&apos;s drawing to a new keyframe</source>
        <translation>このキーフレームの絵を新しいキーフレームにコピーします</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>削除</translation>
    </message>
    <message>
        <source>Remove this keyframe</source>
        <translation>このキーフレームを削除します</translation>
    </message>
    <message>
        <source>Time:</source>
        <translation>時刻:</translation>
    </message>
    <message>
        <source>Start a new segment at this keyframe: each segment is searched on its own (walk… then punch)</source>
        <translation>このキーフレームから新しいセグメントを始めます。セグメントはそれぞれ別に検索されます (歩いて… それからパンチ、のように)</translation>
    </message>
    <message>
        <source>Add keyframe</source>
        <translation>キーフレームを追加</translation>
    </message>
    <message>
        <source>Duplicate keyframe</source>
        <translation>キーフレームを複製</translation>
    </message>
    <message>
        <source>Remove keyframe</source>
        <translation>キーフレームを削除</translation>
    </message>
</context>
<context>
    <name>ms::TimelineTrack</name>
    <message>
        <source>Drag to change the blend&apos;s length</source>
        <translation>ドラッグでブレンドの長さを変更</translation>
    </message>
    <message>
        <source>Drag to trim the clip</source>
        <translation>ドラッグでクリップをトリミング</translation>
    </message>
    <message>
        <source>node %1, %2 = %3</source>
        <translation>ノード %1、%2 = %3</translation>
    </message>
    <message>
        <source>%1 (Clip node %2)
plays output frames %3–%4</source>
        <translation>%1 (クリップノード %2)
出力のフレーム %3–%4 を再生</translation>
    </message>
    <message>
        <source>%1 f</source>
        <translation>%1 f</translation>
    </message>
</context>
<context>
    <name>ms::TransportBar</name>
    <message>
        <source>Previous frame (,)</source>
        <translation>前のフレーム (,)</translation>
    </message>
    <message>
        <source>Play / pause (Space)</source>
        <translation>再生 / 一時停止 (Space)</translation>
    </message>
    <message>
        <source>Next frame (.)</source>
        <translation>次のフレーム (.)</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>ループ</translation>
    </message>
    <message>
        <source>Drag to scrub</source>
        <translation>ドラッグでスクラブ</translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation>再生速度</translation>
    </message>
    <message>
        <source>%1 / %2  %3 s</source>
        <translation>%1 / %2  %3 秒</translation>
    </message>
</context>
</TS>
